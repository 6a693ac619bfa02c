"""Headless Chromium for the study's browser tests (Debian's chromium and chromium-driver
through python3-selenium): `require_browser(name)` exits 77 (skipped, said why) without them;
`headless_chromium()` starts one at 1200×900."""
import shutil
import sys


def require_browser(name):
    try:
        import selenium  # noqa: F401
    except ImportError:
        print(f"{name} skipped: python3-selenium is not installed")
        sys.exit(77)
    if not shutil.which("chromedriver") or not (shutil.which("chromium") or shutil.which("chromium-browser")):
        print(f"{name} skipped: chromium and chromium-driver are not installed")
        sys.exit(77)


def headless_chromium():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    options = webdriver.ChromeOptions()
    for flag in ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--window-size=1200,900"]:
        options.add_argument(flag)
    options.binary_location = shutil.which("chromium") or shutil.which("chromium-browser")
    return webdriver.Chrome(service=Service(executable_path=shutil.which("chromedriver")), options=options)
