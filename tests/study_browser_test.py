#!/usr/bin/env python3
"""`campelo survey serve` driven by a real headless browser (Debian's chromium and chromium-driver
through python3-selenium): a subject enters a code, answers every question — the first by the
keyboard (a digit key), the rest by clicking a mark — and reaches the thank-you page; the export
holds exactly those votes and `survey report` gives them as the per-question means. A screenshot
of the question page is saved (for the README: docs/gallery/study_question.png when SAVE_TO is
given). Exit 77 (skipped, said why) without the browser stack.
Usage: study_browser_test.py CAMPELO SHARED_DIR [SAVE_TO.png]
"""
import csv
import io
import json
import os
import re
import shutil
import sqlite3
import subprocess
import sys
import tempfile

from browser_support import headless_chromium, require_browser

CAMPELO, SHARED = sys.argv[1], sys.argv[2]
SAVE_TO = sys.argv[3] if len(sys.argv) > 3 else ""
require_browser("browser test")
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.common.keys import Keys  # noqa: E402
from selenium.webdriver.support import expected_conditions  # noqa: E402
from selenium.webdriver.support.ui import WebDriverWait  # noqa: E402

work = tempfile.mkdtemp()


def main():
    scan = os.path.join(SHARED, "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png")
    if not os.path.exists(scan):
        scan = os.path.join(work, "scan.png")
        subprocess.run([CAMPELO, "render", "--size", "600x600", "-o", scan, "--quiet"], check=True)
    igea = os.path.join(SHARED, "models/igea.ply")
    questions = []
    for q in range(1, 7):
        render = {"azimuth": 15 * q - 45, "elevation": 10, "crop": [60, 30, 200, 250]}
        if os.path.exists(igea):
            render["mesh"] = igea
        questions.append({"question": q, "characteristic": ["lines", "illumination", "both"][q % 3],
                          "scope": "face", "render": render,
                          "drawing": {"scan": scan, "crop": [410 - 30 + 10 * q, 378, 100, 125]}})
    spec = os.path.join(work, "study.json")
    json.dump({"size": 320, "questions": questions}, open(spec, "w"))
    study, db = os.path.join(work, "study"), os.path.join(work, "votes.sqlite")
    subprocess.run([CAMPELO, "study", "build", spec, "-o", study], check=True, capture_output=True)
    server = subprocess.Popen([CAMPELO, "survey", "serve", study, "--db", db, "--port", "0"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    url = re.search(r"(http://127\.0\.0\.1:\d+/)", server.stdout.readline()).group(1)
    driver = headless_chromium()
    votes = {}
    try:
        wait = WebDriverWait(driver, 20)
        driver.get(url)
        box = wait.until(expected_conditions.presence_of_element_located((By.NAME, "subject")))
        box.send_keys("browser_subject", Keys.ENTER)
        for answered in range(6):
            wait.until(expected_conditions.presence_of_element_located((By.NAME, "p")))
            assert f"Pair {answered + 1} of 6" in driver.page_source
            images = driver.find_elements(By.CSS_SELECTOR, ".pair img")
            assert len(images) == 2 and all(
                driver.execute_script("return arguments[0].naturalWidth", i) > 0 for i in images), \
                "the pair's images did not load"
            # The page names the pair only by its place in the order; the test asks the database.
            p = int(driver.find_element(By.NAME, "p").get_attribute("value"))
            with sqlite3.connect(db) as c:
                order = c.execute("SELECT question_order FROM subjects").fetchone()[0]
            q = int(order.split(",")[p - 1])
            if answered == 0:
                path = SAVE_TO or os.path.join(work, "question.png")
                driver.save_screenshot(path)
                assert os.path.getsize(path) > 10000
                vote = 7
                driver.find_element(By.TAG_NAME, "body").send_keys("7")  # the keyboard path
            else:
                vote = (q * 2 + answered) % 11
                driver.find_element(By.CSS_SELECTOR, f'button[value="{vote}"]').click()
            votes[q] = vote
            wait.until(lambda d: f"Pair {answered + 2} of 6" in d.page_source or "Thank you" in d.page_source)
        assert "Thank you" in driver.page_source
    finally:
        driver.quit()
        server.kill()
        server.wait()
    out = subprocess.run([CAMPELO, "survey", "export", "--db", db, "--study", study], check=True,
                         capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    assert [r["subject"] for r in rows] == ["browser_subject"], rows
    assert {int(k[1:]): int(v) for k, v in rows[0].items() if k != "subject"} == votes
    votes_csv = os.path.join(work, "votes.csv")
    open(votes_csv, "w").write(out)
    report = json.loads(subprocess.run(
        [CAMPELO, "survey", "report", votes_csv, "--scale", "0..10", "--questions", os.path.join(study, "questions.csv"),
         "--format", "json", "--bootstrap", "100", "--control", "none"],
        check=True, capture_output=True, text=True).stdout)
    assert {q["question"]: q["mean"] for q in report["questions"]} == {q: float(v) for q, v in votes.items()}
    print(f"browser: 6 pairs answered in headless chromium (1 by key, 5 by click), the export and "
          f"the report's means are those votes; screenshot {SAVE_TO or 'taken'}")
    shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
