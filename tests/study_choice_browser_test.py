#!/usr/bin/env python3
"""A forced-choice study run end to end in headless Chromium (python3-selenium, Debian's chromium
and chromium-driver): built, served, answered by 12 simulated subjects, exported and analysed.

Three conditions ("drawing", "by example", "procedural") are shown in pairs, every pair four
times (twice with A and B exchanged), 12 questions. Each condition's pictures have their own darkness; a simulated subject
looks at the two images the page shows (their mean luma, read back from a canvas) and picks the
darker with probability 0.75. That is a known preference: the drawing is chosen over either
other condition 75% of the time, the procedural render 25%. The study also asks for consent
and two questions about the subject (age, training), and one visitor declines.

Checked: the sides are counterbalanced (each question's A on the left for exactly 6 of the 12
subjects) and the export's `left` is what the browser showed; `survey choice` on the long
export ranks drawing > by example > procedural by Bradley–Terry, its binomial test rejects
chance for the drawing, and the drawing's pooled Wilson interval covers 0.75; the subjects
export holds each subject's answers and consent time; the visitor who declined left nothing.
Exit 77 (skipped, said why) without the browser stack.
Usage: study_choice_browser_test.py CAMPELO
"""
import csv
import io
import json
import os
import random
import re
import shutil
import sqlite3
import struct
import subprocess
import sys
import tempfile
import zlib

from browser_support import headless_chromium, require_browser

CAMPELO = sys.argv[1]
require_browser("choice browser test")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support import expected_conditions  # noqa: E402
from selenium.webdriver.support.ui import Select, WebDriverWait  # noqa: E402

work = tempfile.mkdtemp()
SUBJECTS, QUESTIONS, PREFERENCE = 12, 12, 0.75
# A condition's pictures: mean value (0..255) of a hatched pattern.
CONDITIONS = {"drawing": 70, "by example": 128, "procedural": 186}


def png(path, width, height, value, seed):
    """An RGB picture of diagonal hatching around a mean value, with a little noise."""
    rng = random.Random(seed)
    rows = []
    for y in range(height):
        row = bytearray([0])
        for x in range(width):
            v = value + (28 if (x + y) % 7 < 3 else -21) + rng.randint(-8, 8)
            v = max(0, min(255, v))
            row += bytes([v, max(0, v - 12), max(0, v - 30)])
        rows.append(bytes(row))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(b"".join(rows))) + chunk(b"IEND", b""))


def make_study():
    pairs = [("drawing", "by example"), ("drawing", "procedural"), ("by example", "procedural")]
    questions, number = [], 0
    # Each pair four times: twice each way round, on pictures of their own.
    for a, b in (pairs + [(b, a) for a, b in pairs]) * 2:
        number += 1
        sides = {}
        for key, condition in (("a", a), ("b", b)):
            path = os.path.join(work, f"q{number}_{key}.png")
            png(path, 90, 110, CONDITIONS[condition], seed=number * 10 + len(key))
            sides[key] = {"condition": condition, "image": path}
        questions.append({"question": number, "kind": "choice",
                          "prompt": "Which of the two is a drawing by hand?", **sides})
    spec = os.path.join(work, "choice.json")
    json.dump({"questions": questions,
               "intro": "Twelve pairs of pictures.",
               "consent": "Your choices are kept without your name.",
               "demographics": [
                   {"name": "age", "label": "Your age", "type": "number", "min": 16, "max": 110,
                    "required": True},
                   {"name": "training", "label": "Training in drawing", "type": "choice",
                    "options": ["none", "some", "professional"]}]},
              open(spec, "w"))
    study = os.path.join(work, "study")
    out = subprocess.run([CAMPELO, "study", "build", spec, "-o", study], check=True, capture_output=True,
                         text=True).stdout
    assert f"{QUESTIONS} questions" in out, out
    return study, questions


MEAN_LUMA = """var img=arguments[0],c=document.createElement('canvas');c.width=img.naturalWidth;
c.height=img.naturalHeight;var x=c.getContext('2d');x.drawImage(img,0,0);
var d=x.getImageData(0,0,c.width,c.height).data,s=0;
for(var i=0;i<d.length;i+=4)s+=0.2126*d[i]+0.7152*d[i+1]+0.0722*d[i+2];return s/(d.length/4);"""


def main():
    study, questions = make_study()
    db = os.path.join(work, "votes.sqlite")
    server = subprocess.Popen([CAMPELO, "survey", "serve", study, "--db", db, "--port", "0"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = re.search(r"(http://127\.0\.0\.1:\d+/)", server.stdout.readline()).group(1)
    driver = headless_chromium()
    seen = {}  # (subject, position) → (darker image on the left, chose left)
    try:
        wait = WebDriverWait(driver, 20)
        # A visitor who does not agree sees no question and leaves nothing.
        driver.get(url)
        wait.until(expected_conditions.presence_of_element_located((By.LINK_TEXT, "I do not agree"))).click()
        wait.until(lambda d: "Nothing was recorded" in d.page_source)
        for subject in range(SUBJECTS):
            driver.get(url)
            box = wait.until(expected_conditions.presence_of_element_located((By.NAME, "subject")))
            box.send_keys(f"subject{subject:02d}")
            driver.find_element(By.NAME, "f_age").send_keys(str(20 + 3 * subject))
            Select(driver.find_element(By.NAME, "f_training")).select_by_visible_text(
                ["none", "some", "professional"][subject % 3])
            driver.find_element(By.NAME, "consent").click()
            driver.find_element(By.TAG_NAME, "button").click()
            for position in range(1, QUESTIONS + 1):
                wait.until(lambda d: f"Pair {position} of {QUESTIONS}" in d.page_source)
                assert 'name="q"' not in driver.page_source
                images = driver.find_elements(By.CSS_SELECTOR, ".pair img")
                wait.until(lambda d: all(d.execute_script("return arguments[0].complete && arguments[0].naturalWidth", i)
                                         for i in images))
                left, right = (driver.execute_script(MEAN_LUMA, i) for i in images)
                darker_left = left < right
                # The subject's whim is a function of what they see, not of the order or the
                # sides the server drew, so the run's counts are the same every time.
                whim = random.Random(f"{subject} {min(left, right):.2f} {max(left, right):.2f}")
                chose_left = darker_left if whim.random() < PREFERENCE else not darker_left
                seen[(f"subject{subject:02d}", position)] = (darker_left, chose_left)
                if position % 2:  # half by the arrow keys, half by clicking
                    driver.find_element(By.TAG_NAME, "body").send_keys(
                        Keys.ARROW_LEFT if chose_left else Keys.ARROW_RIGHT)
                else:
                    driver.find_element(By.CSS_SELECTOR,
                                        f'button[value="{"left" if chose_left else "right"}"]').click()
            wait.until(lambda d: "Thank you" in d.page_source)
        with sqlite3.connect(db) as c:
            assert c.execute("SELECT COUNT(*) FROM subjects").fetchone()[0] == SUBJECTS
    finally:
        driver.quit()
        server.kill()
        server.wait()

    long_csv = os.path.join(work, "long.csv")
    subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", study, "--long", "-o", long_csv],
                   check=True, capture_output=True)
    rows = list(csv.DictReader(open(long_csv)))
    assert len(rows) == SUBJECTS * QUESTIONS and all(r["kind"] == "choice" and r["choice"] in "ab" for r in rows)
    by_number = {q["question"]: q for q in questions}
    for r in rows:
        darker_left, chose_left = seen[(r["subject"], int(r["position"]))]
        q = by_number[int(r["question"])]
        a_darker = CONDITIONS[q["a"]["condition"]] < CONDITIONS[q["b"]["condition"]]
        # What the export says was on the left is what the browser showed, and the choice is
        # the side the subject took.
        assert (r["left"] == "a") == (darker_left == a_darker), r
        assert (r["choice"] == r["left"]) == chose_left, r
    for number in by_number:
        a_left = sum(1 for r in rows if int(r["question"]) == number and r["left"] == "a")
        assert a_left == SUBJECTS // 2, (number, a_left)
    print(f"{SUBJECTS} subjects × {QUESTIONS} choices in headless chromium: each question's A on the left for "
          f"exactly {SUBJECTS // 2}; the export's sides and choices are what the browser showed")

    report = json.loads(subprocess.run(
        [CAMPELO, "survey", "choice", long_csv, "--questions", os.path.join(study, "questions.csv"),
         "--format", "json"], check=True, capture_output=True, text=True).stdout)
    ranking = report["bradley_terry"]["ranking"]
    assert [c["condition"] for c in ranking] == ["drawing", "by example", "procedural"], ranking
    drawing, procedural = ranking[0], ranking[-1]
    assert drawing["comparisons"] == SUBJECTS * QUESTIONS * 2 // 3
    assert drawing["wilson95"][0] <= PREFERENCE <= drawing["wilson95"][1], drawing
    assert procedural["wilson95"][0] <= 1 - PREFERENCE <= procedural["wilson95"][1], procedural
    assert drawing["p_binomial"] < 0.01, drawing
    print(f"survey choice: Bradley–Terry drawing {drawing['strength']:.2f} > by example "
          f"{ranking[1]['strength']:.2f} > procedural {procedural['strength']:.2f}; the drawing won "
          f"{drawing['wins']} of {drawing['comparisons']} (Wilson {drawing['wilson95'][0]:.2f}–"
          f"{drawing['wilson95'][1]:.2f} covers {PREFERENCE}), binomial p = {drawing['p_binomial']:.2g}")

    subjects = list(csv.DictReader(io.StringIO(subprocess.run(
        [CAMPELO, "survey", "export", "--db", db, "--study", study, "--subjects"],
        check=True, capture_output=True, text=True).stdout)))
    assert list(subjects[0]) == ["subject", "started", "consent_ms", "votes", "age", "training"]
    assert [int(s["age"]) for s in subjects] == [20 + 3 * i for i in range(SUBJECTS)]
    assert [s["training"] for s in subjects] == [["none", "some", "professional"][i % 3] for i in range(SUBJECTS)]
    assert all(int(s["consent_ms"]) > 0 and s["votes"] == str(QUESTIONS) for s in subjects)
    print("the subjects export: age, training and consent time of each; the visitor who declined "
          "left no record")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
