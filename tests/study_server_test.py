#!/usr/bin/env python3
"""`campelo survey serve` and `survey export` end to end, over plain HTTP on 127.0.0.1.

A 6-question study (`campelo study build`: renders of the built-in scene beside crops of a
shared scan, or of a render without ../shared; one control pair) is served on a free port. One subject answers every question;
the export holds those votes and `survey report` gives their means. Then 20 subjects answer
concurrently: no vote lost, none duplicated, the p95 latency printed. Then the server is killed
(SIGKILL) in the middle of a second load and restarted on the same database: every acknowledged
vote is there and each subject resumes at the question after their last acknowledged one. Bad
requests get a 4xx and change nothing.
Usage: study_server_test.py CAMPELO SHARED_DIR
"""
import concurrent.futures
import csv
import http.client
import io
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.parse
import urllib.request

CAMPELO, SHARED = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp()


class NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, *args):
        return None


opener = urllib.request.build_opener(NoRedirect)


# Connections the server's side reset, retried as a browser would. On this 2-core VM, with a
# build beside it, about one run in five had one reset among 20 concurrent subjects (Debian's
# cpp-httplib listens with a backlog of 5, compiled into its library). Every request here is
# idempotent (a vote repeated is the same vote); more than a few resets fail the test.
resets = []


def request(url, data=None):
    """(status, location, body) without following redirects."""
    body = urllib.parse.urlencode(data).encode() if isinstance(data, dict) else data
    for attempt in range(3):
        try:
            with opener.open(urllib.request.Request(url, data=body), timeout=20) as r:
                return r.status, r.headers.get("Location", ""), r.read().decode(errors="replace")
        except urllib.error.HTTPError as e:
            return e.code, e.headers.get("Location", ""), e.read().decode(errors="replace")
        except (ConnectionResetError, http.client.RemoteDisconnected):
            if attempt == 2:
                raise
            resets.append(url)


def make_study(folder):
    """6 questions through `campelo study build`: the built-in scene from five azimuths beside
    crops of a shared scan (or of a render without ../shared), and a control repeating q2."""
    scan = os.path.join(SHARED, "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png")
    if not os.path.exists(scan):
        scan = os.path.join(work, "stand_in_scan.png")
        subprocess.run([CAMPELO, "render", "--size", "600x600", "-o", scan, "--quiet"], check=True)
    questions = [{"question": q, "characteristic": ["lines", "illumination", "both"][q % 3],
                  "scope": "face", "expected": "M",
                  "render": {"azimuth": 20 * q, "elevation": 15, "crop": [10, 10, 96, 120]},
                  "drawing": {"scan": scan, "crop": [380 + 5 * q, 378, 100, 125]}}
                 for q in range(1, 6)]
    spec = os.path.join(work, "study.json")
    json.dump({"size": 160, "questions": questions, "controls": [{"question": 6, "repeats": 2}]},
              open(spec, "w"))
    out = subprocess.run([CAMPELO, "study", "build", spec, "-o", folder], check=True,
                         capture_output=True, text=True).stdout
    assert "6 questions (1 controls), 5 renders, 1 mesh(es) loaded" in out, out
    for q in range(1, 7):
        for side in ("render", "drawing"):
            assert os.path.getsize(os.path.join(folder, "pairs", f"q{q}_{side}.png")) > 0
    assert open(os.path.join(folder, "pairs", "q6_render.png"), "rb").read() == \
        open(os.path.join(folder, "pairs", "q2_render.png"), "rb").read()
    # A bad study file writes nothing.
    bad = os.path.join(work, "bad.json")
    json.dump({"questions": [dict(questions[0], render={"crop": [0, 0, 9999, 10]})]}, open(bad, "w"))
    r = subprocess.run([CAMPELO, "study", "build", bad, "-o", os.path.join(work, "bad_out")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and "crop" in r.stderr and not os.path.exists(os.path.join(work, "bad_out")), r.stderr
    print("study build: 6 questions, 5 renders from one mesh load, the control a copy of q2")


def start(study, db, *flags):
    proc = subprocess.Popen([CAMPELO, "survey", "serve", study, "--db", db, "--port", "0", *flags],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = proc.stdout.readline()
    m = re.search(r"(http://127\.0\.0\.1:\d+/) \(admin: \S+t=([0-9a-f]+)\)", line)
    assert m, f"no URL from the server: {line!r}"
    return proc, m.group(1), m.group(2)


def export(db, study):
    out = subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", study],
                         check=True, capture_output=True, text=True).stdout
    return list(csv.DictReader(io.StringIO(out)))


def begin(base, subject):
    status, location, _ = request(base + "start", {"subject": subject})
    assert status == 303, (status, subject)
    return urllib.parse.urljoin(base, location)


def question_at(db, subject, position):
    """The question at a place in a subject's order: the page names the pair only by its place
    (a subject cannot tell a control from its original), so the test asks the database."""
    with sqlite3.connect(db) as c:
        order = c.execute("SELECT question_order FROM subjects WHERE id = ?", (subject,)).fetchone()[0]
    return int(order.split(",")[position - 1])


def answer_all(base, link, vote_of, acked=None, latencies=None, db=None):
    """Answers until done; vote_of(question) → vote. Records acknowledged votes."""
    query = urllib.parse.parse_qs(urllib.parse.urlparse(link).query)
    s, t = query["s"][0], query["t"][0]
    while True:
        status, _, page = request(link)
        assert status == 200, status
        m = re.search(r'name="p" value="(\d+)"', page)
        if not m:
            assert "Thank you" in page
            return
        assert 'name="q"' not in page, "the page names the question"
        p = int(m.group(1))
        q = question_at(db or DB[0], s, p)
        start_time = time.perf_counter()
        status, location, _ = request(base + "vote", {"s": s, "t": t, "p": p, "vote": vote_of(q)})
        if latencies is not None:
            latencies.append(time.perf_counter() - start_time)
        assert status == 303, (status, s, q)
        if acked is not None:
            acked.append((s, q, vote_of(q)))


DB = [""]  # the database answer_all reads the orders from, unless told another


def main():
    study, db = os.path.join(work, "study"), os.path.join(work, "votes.sqlite")
    DB[0] = db
    make_study(study)
    proc, base, admin = start(study, db, "--starts-per-minute", "1000")
    try:
        # One subject, every question.
        link = begin(base, "first")
        status, _, page = request(link)
        assert status == 200 and "Pair 1 of 6" in page and "/img/" in page
        # Image names say nothing of the question (a hash with a salt of this server's).
        names = re.findall(r'src="/img/([^"]+)"', page)
        assert len(names) == 2 and all(re.fullmatch(r"[0-9a-f]{16}\.png", n) for n in names), names
        assert request(base + "img/q1_render.png")[0] == 404
        assert request(base + "img/" + names[0])[0] == 200
        open(os.path.join(work, "question_page.html"), "w").write(page)
        votes = {q: (q * 3) % 11 for q in range(1, 7)}
        answer_all(base, link, votes.get)
        rows = export(db, study)
        assert [r["subject"] for r in rows] == ["first"]
        assert {int(k[1:]): int(v) for k, v in rows[0].items() if k != "subject"} == votes
        csv_path = os.path.join(work, "votes.csv")
        subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", study, "-o", csv_path],
                       check=True, capture_output=True)
        report = json.loads(subprocess.run(
            [CAMPELO, "survey", "report", csv_path, "--questions", os.path.join(study, "questions.csv"),
             "--format", "json", "--bootstrap", "100", "--control", "none"],
            check=True, capture_output=True, text=True).stdout)
        means = {q["question"]: q["mean"] for q in report["questions"]}
        assert means == {q: float(v) for q, v in votes.items()}, means
        print("one subject: 6 votes exported, report means equal the votes")
        # The tidy long export: what the database knows of each vote, and the same report.
        long_path = os.path.join(work, "votes_long.csv")
        subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", study, "--long", "-o", long_path],
                       check=True, capture_output=True)
        tidy = list(csv.DictReader(open(long_path)))
        assert list(tidy[0]) == ["subject", "question", "kind", "vote", "choice", "left", "position",
                                 "started", "answered", "response_ms", "scale", "consent_ms"], list(tidy[0])
        assert all(r["kind"] == "rating" and r["left"] in ("render", "drawing") for r in tidy)
        assert sorted(int(r["position"]) for r in tidy) == list(range(1, 7))
        assert {int(r["question"]): int(r["vote"]) for r in tidy} == votes
        assert all(r["scale"] == "0..10" and r["started"] and r["answered"] for r in tidy)
        assert all(0 <= int(r["response_ms"]) < 60000 for r in tidy), [r["response_ms"] for r in tidy]
        long_report = json.loads(subprocess.run(
            [CAMPELO, "survey", "report", long_path, "--questions", os.path.join(study, "questions.csv"),
             "--format", "json", "--bootstrap", "100", "--control", "none"],
            check=True, capture_output=True, text=True).stdout)
        assert {q["question"]: q["mean"] for q in long_report["questions"]} == means
        print("the long export: position, times and response ms per vote; the same report")

        # 20 subjects at once.
        acked, latencies = [], []
        with concurrent.futures.ThreadPoolExecutor(20) as pool:
            futures = [pool.submit(lambda i=i: answer_all(base, begin(base, f"s{i:02d}"),
                                                           lambda q, i=i: (i + q) % 11, acked, latencies))
                       for i in range(20)]
            for f in futures:
                f.result()
        rows = export(db, study)
        assert len(rows) == 21 and len({r["subject"] for r in rows}) == 21
        stored = {(r["subject"], int(k[1:])): int(v) for r in rows for k, v in r.items()
                  if k != "subject" and v != ""}
        assert all(stored[(s, q)] == v for s, q, v in acked) and len(acked) == 120
        assert len(resets) <= 3, f"{len(resets)} connections reset under load"
        if resets:
            print(f"{len(resets)} connection(s) reset by the server and retried")
        latencies.sort()
        p95 = latencies[int(0.95 * len(latencies)) - 1] * 1000
        print(f"20 concurrent subjects: 120 votes acknowledged, 120 stored, no duplicate; "
              f"p95 vote latency {p95:.1f} ms")
        status, _, page = request(base + f"admin?t={admin}")
        assert status == 200 and "21 participants started, 21 finished" in page, page[-200:]

        # Bad requests: 4xx, nothing changes.
        before = export(db, study)
        s_token = urllib.parse.parse_qs(urllib.parse.urlparse(link).query)["t"][0]
        bad = [
            ("vote 11", base + "vote", {"s": "first", "t": s_token, "p": 1, "vote": 11}, 400),
            ("vote x", base + "vote", {"s": "first", "t": s_token, "p": 1, "vote": "x"}, 400),
            ("vote 5.5", base + "vote", {"s": "first", "t": s_token, "p": 1, "vote": "5.5"}, 400),
            ("another's token", base + "vote", {"s": "s01", "t": s_token, "p": 1, "vote": 0}, 403),
            ("no such pair", base + "vote", {"s": "first", "t": s_token, "p": 99, "vote": 1}, 400),
            ("pair 0", base + "vote", {"s": "first", "t": s_token, "p": 0, "vote": 1}, 400),
            ("bad subject id", base + "start", {"subject": "../etc"}, 400),
            ("taken id", base + "start", {"subject": "s01"}, 403),
            ("traversal", base + "img/..%2Fquestions.csv", None, 404),
            ("traversal 2", base + "img/../questions.csv", None, 404),
            ("10 MB body", base + "vote", b"s=first&vote=" + b"5" * (10 << 20), 413),
            ("admin without token", base + "admin", None, 403),
        ]
        for name, url, data, expected in bad:
            status, _, _ = request(url, data)
            assert status == expected, (name, status)
        assert export(db, study) == before, "a bad request changed the votes"
        print(f"{len(bad)} bad requests: each {', '.join(str(b[3]) for b in bad)}; votes unchanged")

        # Killed mid-load, restarted on the same database.
        acked2, links = [], {}
        stop = threading.Event()

        def subject(i):
            links[i] = begin(base, f"k{i:02d}")
            try:
                answer_all(base, links[i], lambda q: 5, acked2)
            except Exception:
                pass  # the server died under us
        threads = [threading.Thread(target=subject, args=(i,)) for i in range(10)]
        for t in threads:
            t.start()
        while len(acked2) < 15:
            time.sleep(0.002)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        for t in threads:
            t.join()
        proc, base2, _ = start(study, db, "--starts-per-minute", "1000")
        stored = {(r["subject"], int(k[1:])) for r in export(db, study) for k, v in r.items()
                  if k != "subject" and v != ""}
        lost = [a for a in acked2 if (a[0], a[1]) not in stored]
        assert not lost, f"acknowledged votes lost: {lost}"
        for i, link in links.items():
            mine = sum(1 for s, q, v in acked2 if s == f"k{i:02d}")
            status, _, page = request(base2 + link.split("/", 3)[3])
            assert status == 200
            if mine < 6:
                m = re.search(r"Pair (\d+) of 6", page)
                assert m and int(m.group(1)) >= mine + 1, (i, mine, page[:300])
        print(f"SIGKILL after {len(acked2)} acknowledged votes: none lost after the restart; "
              f"{len(links)} subjects resume")
        seven_point_study()
        rebuilding(study, db)
        limits(study)
        slow_clients(study)
        full_disk(study)
    finally:
        proc.kill()
        proc.wait()
        shutil.rmtree(work, ignore_errors=True)
    print("study server test: passed")


def full_disk(study):
    """A database on a full disk (a 256 kB tmpfs the test mounts; skipped without root): a vote
    gets 503 with no path in the page (it was 400 "…/votes.sqlite: not a campelo study
    database (database or disk is full)"), the reason goes to the server's terminal, and once
    there is room the same vote is taken."""
    mnt = os.path.join(work, "full")
    os.makedirs(mnt)
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "campelo-full", mnt],
                                           capture_output=True).returncode != 0:
        print("skip: the full-disk case needs root and a tmpfs mount")
        return
    proc = None
    try:
        db = os.path.join(mnt, "votes.sqlite")
        proc, base, _ = start(study, db)
        link = begin(base, "filler")
        s, t = (urllib.parse.parse_qs(urllib.parse.urlparse(link).query)[k][0] for k in ("s", "t"))
        fd = os.open(os.path.join(mnt, "ballast"), os.O_WRONLY | os.O_CREAT)
        try:
            while True:
                os.write(fd, b"\0" * 4096)
        except OSError:
            pass
        os.close(fd)
        statuses = []
        for p in range(1, 7):
            status, _, page = request(base + "vote", {"s": s, "t": t, "p": p, "vote": 5})
            statuses.append(status)
            if status == 503:
                assert mnt not in page and "try again" in page, page
        assert 503 in statuses, statuses
        os.remove(os.path.join(mnt, "ballast"))
        status, _, _ = request(base + "vote", {"s": s, "t": t, "p": 6, "vote": 5})
        assert status == 303, status
        proc.kill()
        out = proc.stdout.read()
        assert "cannot be written" in out and "full" in out, out[-300:]
    finally:
        if proc:
            proc.kill()
            proc.wait()
        subprocess.run(["umount", mnt])
    print(f"a full disk: votes answered {sorted(set(statuses))} (503 with no path, the reason on the "
          "server's terminal), taken again once there is room")


def slow_clients(study):
    """Slow and idle connections do not stop the study: 8 clients dripping a header line every
    second and 20 idle ones (before: cpp-httplib's 8 workers, a 5 s timeout per read and no
    total deadline kept every other client waiting indefinitely) leave a page fast, and every
    connection is closed at the deadline whatever it does."""
    import socket
    db = os.path.join(work, "slow.sqlite")
    proc, base, _ = start(study, db, "--connection-deadline", "4")
    port = int(base.rsplit(":", 1)[1].strip("/"))
    stop = threading.Event()
    closed_after = []

    def drip():
        s = socket.create_connection(("127.0.0.1", port))
        opened = time.monotonic()
        s.sendall(b"GET / HTTP/1.1\r\nHost: x\r\n")
        s.settimeout(0.2)
        while not stop.is_set():
            try:
                s.sendall(b"X-Slow: 1\r\n")
                if s.recv(1) == b"":
                    break
            except socket.timeout:
                continue
            except OSError:
                break
            time.sleep(0.8)
        else:
            s.close()
            return
        closed_after.append(time.monotonic() - opened)
        s.close()
    try:
        drippers = [threading.Thread(target=drip) for _ in range(8)]
        for t in drippers:
            t.start()
        idle = [socket.create_connection(("127.0.0.1", port)) for _ in range(20)]
        time.sleep(1.5)
        began = time.monotonic()
        status, _, page = request(base)
        took = time.monotonic() - began
        assert status == 200 and "participant code" in page, status
        # Before: indefinitely. The bound leaves room for a loaded CI machine.
        assert took < 3.0, f"a page took {took:.2f} s beside 8 slow and 20 idle clients"
        for t in drippers:
            t.join(timeout=15)
        stop.set()
        assert len(closed_after) == 8 and all(3 < t < 12 for t in closed_after), closed_after
        for s in idle:
            s.close()
    finally:
        stop.set()
        proc.kill()
        proc.wait()
    print(f"8 dripping and 20 idle connections: a page in {took * 1000:.0f} ms; every dripping "
          f"connection cut at the 4 s deadline ({min(closed_after):.1f}–{max(closed_after):.1f} s)")


def limits(study):
    """What one client cannot do: start subjects by the thousand (2,000 from one client took 10 s
    and all counted), read a token from the database file, ask an image 1,000 times over in one
    Range, or post a body over the stated 8 kB."""
    db = os.path.join(work, "limits.sqlite")
    proc, base, admin = start(study, db, "--starts-per-minute", "25", "--max-subjects", "40")
    try:
        answers = [request(base + "start", {"subject": f"flood{i}"}) for i in range(60)]
        statuses = [a[0] for a in answers]
        # A start whose connection was reset and retried counts twice, so allow a few fewer.
        created = statuses.count(303)
        assert 20 <= created <= 25 and statuses == [303] * created + [429] * (60 - created), statuses
        with sqlite3.connect(db) as c:
            assert created <= c.execute("SELECT COUNT(*) FROM subjects").fetchone()[0] <= 25
            tokens = [t for (t,) in c.execute("SELECT token FROM subjects")]
        assert all(t.startswith("sha256:") and len(t) == 71 for t in tokens), tokens[:2]
        assert oct(os.stat(db).st_mode & 0o777) == "0o600", oct(os.stat(db).st_mode)
        status, _, page = request(base + f"admin?t={admin}")
        assert status == 200 and "participants started" in page
        assert request(base + f"admin?t={admin[:-1]}0")[0] == 403
        # The link still opens its subject (the token is checked against its digest).
        token = urllib.parse.parse_qs(urllib.parse.urlparse(answers[0][1]).query)["t"][0]
        assert request(urllib.parse.urljoin(base, answers[0][1]))[0] == 200
        assert request(base + f"q?s=flood0&t={token[:-1]}{'0' if token[-1] != '0' else '1'}")[0] == 403
        ranges = urllib.request.Request(base + "img/x.png", headers={"Range": "bytes=" + ",".join(["0-10"] * 1000)})
        try:
            opener.open(ranges, timeout=10)
            assert False, "a 1000-part Range was served"
        except urllib.error.HTTPError as e:
            assert e.code == 416, e.code
        assert request(base + "vote", b"s=a&t=b&p=1&vote=" + b"5" * 9000)[0] == 413
    finally:
        proc.kill()
        proc.wait()
    # The subject cap: 40, from addresses the limit per minute does not stop.
    db2 = os.path.join(work, "cap.sqlite")
    proc, base, _ = start(study, db2, "--starts-per-minute", "1000", "--max-subjects", "40")
    try:
        statuses = [request(base + "start", {"subject": f"cap{i}"})[0] for i in range(45)]
        created = statuses.count(303)
        assert 35 <= created <= 40 and statuses == [303] * created + [503] * (45 - created), statuses
        with sqlite3.connect(db2) as c:
            assert c.execute("SELECT COUNT(*) FROM subjects").fetchone()[0] == 40
    finally:
        proc.kill()
        proc.wait()
    print("one address: 25 starts a minute then 429; 40 subjects then 503; tokens kept as "
          "SHA-256, the database 0600; a 1000-part Range 416; a 9 kB body 413")


def rebuilding(study, db):
    """Votes stay tied to the pairs they were cast against: a study whose database holds votes
    is never rebuilt, a served database is never reused for another study, and an existing
    study without votes is replaced only with --force."""
    spec = os.path.join(work, "study.json")
    for force in ([], ["--force"]):
        r = subprocess.run([CAMPELO, "study", "build", spec, "-o", study] + force, capture_output=True, text=True)
        assert r.returncode == 2 and "votes cast against these pairs" in r.stderr and db in r.stderr, r.stderr
    r = subprocess.run([CAMPELO, "survey", "serve", os.path.join(work, "seven"), "--db", db, "--port", "0"],
                       capture_output=True, text=True, timeout=30)
    assert r.returncode == 2 and "another study" in r.stderr, r.stderr
    fresh = os.path.join(work, "fresh")
    subprocess.run([CAMPELO, "study", "build", spec, "-o", fresh], check=True, capture_output=True)
    r = subprocess.run([CAMPELO, "study", "build", spec, "-o", fresh], capture_output=True, text=True)
    assert r.returncode == 2 and "--force" in r.stderr, r.stderr
    subprocess.run([CAMPELO, "study", "build", spec, "-o", fresh, "--force"], check=True, capture_output=True)
    print("a study with votes is not rebuilt (even with --force), its database serves no other "
          "study, and a study without votes is replaced only with --force")


def seven_point_study():
    """A study of the researcher's own scale: 1..7 with their words at its ends (one with markup,
    which the page must show as text), and a control. The page offers 1..7, a vote of 0 or 8 is
    refused, and the report of the export takes the study's scale, thresholds and control with
    no flags."""
    folder, db = os.path.join(work, "seven"), os.path.join(work, "seven.sqlite")
    scan = os.path.join(work, "seven_scan.png")
    subprocess.run([CAMPELO, "render", "--size", "300x300", "-o", scan, "--quiet"], check=True)
    questions = [{"question": q, "characteristic": "both", "expected": "M",
                  "render": {"azimuth": 30 * q, "crop": [10, 10, 96, 120]},
                  "drawing": {"scan": scan, "crop": [40 + 10 * q, 40, 100, 125]}} for q in (1, 2, 3)]
    spec = os.path.join(work, "seven.json")
    json.dump({"size": 160, "questions": questions, "controls": [{"question": 4, "repeats": 1}],
               "scale": {"lo": 1, "hi": 7, "low_label": "not <b>alike</b>", "high_label": "the same"},
               "intro": "A study of <i>drawing</i>.\n\nIt takes five minutes.",
               "instructions": "Look at the hatching first.",
               "consent": "Your marks are kept without your name & may be published.",
               "thanks": "Write to us at <study@example.org>."},
              open(spec, "w"))
    subprocess.run([CAMPELO, "study", "build", spec, "-o", folder], check=True, capture_output=True)
    proc, base, admin = start(folder, db)
    try:
        # The researcher's words, escaped; no question and no record without consent.
        status, _, home = request(base)
        assert status == 200 and "<p>A study of &lt;i&gt;drawing&lt;/i&gt;.</p><p>It takes five minutes.</p>" in home, home
        assert "without your name &amp; may be published" in home and 'name="consent"' in home
        status, _, declined = request(base + "declined")
        assert status == 200 and "Nothing was recorded" in declined
        status, _, _ = request(base + "start", {"subject": "refuser"})
        assert status == 400
        status, _, progress = request(base + f"admin?t={admin}")
        assert "0 participants started" in progress, progress
        status, location, _ = request(base + "start", {"subject": "likert", "consent": "yes"})
        assert status == 303, status
        link = urllib.parse.urljoin(base, location)
        status, _, page = request(link)
        assert status == 200 and "<p>Look at the hatching first.</p>" in page
        marks = re.findall(r'name="vote" value="(-?\d+)"', page)
        assert marks == [str(v) for v in range(1, 8)], marks
        assert "not &lt;b&gt;alike&lt;/b&gt;" in page and "<b>alike" not in page and "the same" in page
        query = urllib.parse.parse_qs(urllib.parse.urlparse(link).query)
        p = int(re.search(r'name="p" value="(\d+)"', page).group(1))
        for bad in (0, 8):
            status, _, _ = request(base + "vote", {"s": query["s"][0], "t": query["t"][0], "p": p, "vote": bad})
            assert status == 400, (bad, status)
        votes = {1: 7, 2: 4, 3: 1, 4: 6}
        answer_all(base, link, votes.get, db=db)
        status, _, done = request(link)
        assert "Write to us at &lt;study@example.org&gt;." in done, done
    finally:
        proc.kill()
        proc.wait()
    csv_path = os.path.join(work, "seven.csv")
    subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", folder, "-o", csv_path],
                   check=True, capture_output=True)
    report = json.loads(subprocess.run(
        [CAMPELO, "survey", "report", csv_path, "--questions", os.path.join(folder, "questions.csv"),
         "--format", "json", "--bootstrap", "100"], check=True, capture_output=True, text=True).stdout)
    assert report["scale"] == [1, 7], report["scale"]
    assert abs(report["thresholds"]["low"] - 3.7) < 1e-9 and abs(report["thresholds"]["high"] - 4.6) < 1e-9
    assert [q["class"] for q in report["questions"]] == ["H", "M", "L", "H"]
    assert report["reliability"]["control_pair"]["questions"] == [1, 4], report["reliability"]["control_pair"]
    tidy = list(csv.DictReader(io.StringIO(subprocess.run(
        [CAMPELO, "survey", "export", "--db", db, "--study", folder, "--long"],
        check=True, capture_output=True, text=True).stdout)))
    assert {r["subject"] for r in tidy} == {"likert"} and all(int(r["consent_ms"]) > 0 for r in tidy)
    assert all(r["scale"] == "1..7" for r in tidy)
    print("a 1..7 study with consent: the researcher's words escaped, no subject without consent, "
          "the page offers 1..7, 0 and 8 refused; the report takes the study's scale, thresholds "
          "3.7/4.6 and control Q1 vs Q4 unasked; the long export holds the consent time")


if __name__ == "__main__":
    main()
