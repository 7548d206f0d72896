#!/usr/bin/python3
"""The designers' page in headless Chromium against a real `snowdem serve`.

Starts the server on a free loopback port with a fresh SQLite file, then, at
1280x720: designs a study with one bad field and sees the server's error beside
it, fixes it, submits a tiny study, sees every run reach succeeded, the table,
the comparisons and a frame image; saves one of its boards (a second save
under the same name, not confirmed, is refused beside the name; confirmed, it
overwrites the saved board); renames the saved board; starts a new design from
the saved board and from a past study's board, then deletes the saved board.
At 390 px wide: submits a design by keyboard alone (Tab to the button, Enter),
follows it to the end, finds every study in the server's list of past studies
with its runs counted, filters it by name, deletes the cancelled study from its
page, and opens its own study again from the list; every table stays inside
the screen (it scrolls in its box), measured. At 1280 again: a sweep designed
in the form (a bad step count refused beside its field first) shows its slopes
and its chart; the list sorted by a metric in both directions is the server's
order; two studies ticked open side by side, next to each other at 1280 px and
one above the other at 390 px; a study opened beside another while it runs
follows to its end in place. At 390 px the sweep form fits the screen. Fails
on any JavaScript console error, a failed request among them. Screenshots go
to --artifacts.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support import expected_conditions as ec
from selenium.webdriver.support.ui import Select, WebDriverWait

# The smallest study the schema allows that still moves a board over snow: a
# 0.6 m x 0.5 m bed of one layer of 3 cm grains, 0.1 s of simulated time, on
# one bed (the default is 4, more until resolved).
TINY = {
    "/bed_count": "1",
    "/snow/particle_diameter_m": "0.03",
    "/snow/normal_stiffness_N_m": "10000",
    "/bed/length_m": "0.6",
    "/bed/width_m": "0.5",
    "/bed/layers": "1",
    "/bed/settle_max_time_s": "0.1",
    "/run/duration_s": "0.1",
    "/run/start_from_uphill_m": "0.3",
}
# The study refused on purpose (a field out of range); no other request may fail.
REFUSED_STUDY = re.compile(r"/v1/studies - Failed to load resource: the server responded with a status of 422")
# A board saved twice under one name, on purpose.
REFUSED_BOARD = re.compile(r"/v1/boards - Failed to load resource: the server responded with a status of 409")

# Every visible table's box (its scrolling wrapper) inside the screen, and the page no wider than it.
FITS_JS = """
const w = document.documentElement.clientWidth;
const bad = [];
for (const t of document.querySelectorAll('table.data')) {
  if (!t.offsetParent) continue;
  const box = t.closest('.scroll') || t;
  const r = box.getBoundingClientRect();
  if (r.left < -0.5 || r.right > w + 0.5) bad.push(`${t.id || t.className}: ${r.left}..${r.right} of ${w}`);
}
const page = document.documentElement.scrollWidth;
if (page > w) bad.push(`the page is ${page} px wide in ${w}`);
return bad;
"""


def tiny_study(name):
    """TINY as a study document, for requests made without the page."""
    doc = {"name": name}
    for pointer, value in TINY.items():
        *sections, key = pointer.strip("/").split("/")
        parent = doc
        for section in sections:
            parent = parent.setdefault(section, {})
        parent[key] = float(value) if "." in value else int(value)
    return doc


def api_json(base, path, body=None):
    req = urllib.request.Request(base + path, data=None if body is None else json.dumps(body).encode(),
                                 headers={"Content-Type": "application/json"} if body is not None else {})
    with urllib.request.urlopen(req) as r:
        return json.load(r)


def field_id(pointer):
    return "f" + re.sub(r"[^A-Za-z0-9_]", "-", pointer)


class Page:
    def __init__(self, driver, base, artifacts):
        self.d = driver
        self.base = base
        self.artifacts = artifacts
        self.wait = WebDriverWait(driver, 20)

    def shot(self, name):
        """A screenshot of the whole page, not just the viewport."""
        height = self.d.execute_script("return document.documentElement.scrollHeight")
        width = self.d.execute_script("return document.documentElement.clientWidth")
        png = self.d.execute_cdp_cmd("Page.captureScreenshot", {
            "format": "png", "captureBeyondViewport": True,
            "clip": {"x": 0, "y": 0, "width": width, "height": height, "scale": 1}})["data"]
        import base64
        with open(os.path.join(self.artifacts, name + ".png"), "wb") as f:
            f.write(base64.b64decode(png))

    def load(self, fragment="#/design"):
        self.d.get(self.base + "/" + fragment)
        try:
            self.wait.until(lambda d: d.execute_script("return document.body.dataset.ready === 'true'"))
        except Exception:
            raise AssertionError("the page did not start: " + json.dumps(self.d.get_log("browser")) + " notice: " +
                                 self.d.find_element(By.ID, "notice").text)

    def field(self, pointer):
        return self.d.find_element(By.ID, field_id(pointer))

    def open_groups(self):
        for details in self.d.find_elements(By.CSS_SELECTOR, "#form-fields details.group:not([open])"):
            self.d.execute_script("arguments[0].open = true", details)

    def set(self, pointer, value):
        e = self.field(pointer)
        self.d.execute_script("arguments[0].scrollIntoView({block: 'center'})", e)
        e.clear()
        if value:
            e.send_keys(value)

    def set_filter(self, name):
        """Filters the past studies by name (Apply)."""
        box = self.d.find_element(By.CSS_SELECTOR, "#studies-filter input[name=name]")
        box.clear()
        if name:
            box.send_keys(name)
        self.d.find_element(By.CSS_SELECTOR, "#studies-filter button[type=submit]").click()

    def assert_fits(self, where):
        bad = self.d.execute_script(FITS_JS)
        assert not bad, f"{where} overflows the screen: {bad}"

    def click(self, by, what):
        e = self.wait.until(ec.element_to_be_clickable((by, what)))
        self.d.execute_script("arguments[0].scrollIntoView({block: 'center'})", e)
        e.click()
        return e

    def text_of(self, element_id):
        """textContent, also of an element inside a closed <details>."""
        return self.d.execute_script("return document.getElementById(arguments[0]).textContent", element_id)

    def error_of(self, pointer):
        return self.d.find_element(By.ID, field_id(pointer) + "-err")

    def study_badge(self):
        """The study's status as the page shows it (read in one script: the page redraws it each poll)."""
        return self.d.execute_script("return document.querySelector('#study-status .badge')?.textContent ?? ''")

    def wait_study_done(self, timeout_s=120):
        WebDriverWait(self.d, timeout_s).until(lambda d: self.study_badge() in ("succeeded", "failed", "cancelled"))
        return self.study_badge()

    def texts(self, selector):
        """The text of every element a selector finds, read in one script (the page redraws as events come)."""
        return self.d.execute_script(
            "return [...document.querySelectorAll(arguments[0])].map((e) => e.textContent)", selector)

    def check_results(self, boards):
        # after 'done' the page reads the study once more and redraws: wait for the final rows
        WebDriverWait(self.d, 20).until(lambda d: len(self.texts("#stats-table tbody tr")) == boards and all(
            "succeeded" in t and "100 %" in t for t in self.texts("#runs-table tbody tr")))
        rows = self.texts("#runs-table tbody tr")
        assert len(rows) == boards, f"{len(rows)} run rows, expected {boards}"
        stats = self.texts("#stats-table tbody tr td:first-of-type")
        assert len(stats) == boards and all(re.search(r"\d", t) for t in stats), f"the table holds no number: {stats}"
        assert self.texts("#comparisons-table tbody tr"), "no comparison row"
        verdicts = set(self.texts("#comparisons-table .verdict"))
        assert verdicts and verdicts <= {"greater", "less", "equivalent", "unresolved"}, f"verdicts {verdicts}"
        # the frame player shows a decoded PNG
        WebDriverWait(self.d, 20).until(lambda d: d.execute_script(
            "const i = document.getElementById('player-image'); return !i.hidden && i.complete && i.naturalWidth > 0"))
        # every chart either drawn or explained
        WebDriverWait(self.d, 30).until(lambda d: d.execute_script(
            "const f = [...document.querySelectorAll('#charts figure')];"
            "return f.length === 4 && f.every((x) => x.querySelector('img') || x.querySelector('p.hint'))"))


def start_server(args, tmp):
    log = open(os.path.join(tmp, "serve.log"), "w+")
    proc = subprocess.Popen([args.snowdem, "serve", "--listen", "127.0.0.1:0", "--db", os.path.join(tmp, "snowdem.db"),
                             "--workers", "1", "--threads", "1", "--bed-cache", args.bed_cache],
                            stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 20
    while time.time() < deadline:
        log.seek(0)
        m = re.search(r"listening on (http://127\.0\.0\.1:\d+)", log.read())
        if m:
            return proc, m.group(1)
        if proc.poll() is not None:
            break
        time.sleep(0.1)
    log.seek(0)
    raise RuntimeError("snowdem serve did not start:\n" + log.read())


def make_driver(args, width, height):
    o = webdriver.ChromeOptions()
    o.binary_location = args.chromium
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              f"--window-size={width},{height}", "--force-device-scale-factor=1"):
        o.add_argument(a)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    d = webdriver.Chrome(service=Service(executable_path=args.chromedriver), options=o)
    d.set_window_size(width, height)
    return d


def console_errors(driver, allowed=None):
    """The console's errors since the last call, less the network ones `allowed` matches."""
    bad = []
    for entry in driver.get_log("browser"):
        if entry["level"] != "SEVERE":
            continue
        if entry.get("source") == "network" and allowed and allowed.search(entry["message"]):
            continue
        bad.append(entry["message"])
    return bad


def desktop(args, base):
    d = make_driver(args, 1280, 720)
    try:
        p = Page(d, base, args.artifacts)
        p.load()
        assert d.find_element(By.ID, "view-design").is_displayed()
        p.open_groups()
        p.set("/name", "browser-tiny")
        for pointer, value in TINY.items():
            p.set(pointer, value)
        p.set("/boards/0/name", "R10")
        p.set("/boards/0/sidecut_radius_m", "10")
        p.set("/boards/0/length_m", "9")  # above the schema's 2.5 m
        add = d.find_element(By.XPATH, "//button[normalize-space()='Add a board']")
        d.execute_script("arguments[0].scrollIntoView({block: 'center'})", add)
        add.click()
        p.set("/boards/1/name", "R5")
        p.set("/boards/1/sidecut_radius_m", "5")
        d.find_element(By.ID, "submit-study").click()
        err = p.wait.until(ec.visibility_of_element_located((By.ID, field_id("/boards/0/length_m") + "-err")))
        assert "2.5" in err.text, f"error beside the field: {err.text!r}"
        assert p.field("/boards/0/length_m").get_attribute("aria-invalid") == "true"
        summary = d.find_element(By.ID, "form-errors")
        assert summary.is_displayed() and "/boards/0/length_m" in summary.text, summary.text
        assert not p.error_of("/boards/0/width_m").is_displayed(), "an error beside a field the server did not name"
        p.shot("1280-design-error")
        errors = console_errors(d, REFUSED_STUDY)
        assert not errors, f"console errors: {errors}"
        # board 1 copied board 0's bad length: fix both, submit
        p.set("/boards/0/length_m", "")
        p.set("/boards/1/length_m", "")
        d.find_element(By.ID, "submit-study").click()
        p.wait.until(lambda d: re.match(r".*#/studies/\d+$", d.current_url))
        tiny_id = d.current_url.rsplit("/", 1)[1]
        p.wait.until(ec.visibility_of_element_located((By.CSS_SELECTOR, "#runs-table tbody tr")))
        p.shot("1280-study-progress")
        status = p.wait_study_done()
        assert status == "succeeded", f"study ended {status}"
        p.check_results(boards=2)
        p.shot("1280-study-done")
        # a new design from this study: the form holds its settings
        d.find_element(By.ID, "study-reuse").click()
        p.wait.until(lambda d: d.find_element(By.ID, "view-design").is_displayed())
        assert p.field("/name").get_attribute("value") == "browser-tiny"
        assert p.field("/boards/1/name").get_attribute("value") == "R5"
        assert p.field("/bed/length_m").get_attribute("value") == "0.6"
        # board R10 saved on its own; a second save under its name is refused beside the name
        p.click(By.CSS_SELECTOR, "button[data-save-board='0']")
        p.wait.until(lambda d: "saved" in p.text_of("library-status"))
        boards = api_json(p.base, "/v1/boards")["boards"]
        assert [b["name"] for b in boards] == ["R10"] and boards[0]["board"]["sidecut_radius_m"] == 10, boards
        p.click(By.CSS_SELECTOR, "button[data-save-board='0']")
        p.wait.until(ec.alert_is_present()).dismiss()  # "Overwrite it?" no
        err = p.wait.until(ec.visibility_of_element_located((By.ID, field_id("/boards/0/name") + "-err")))
        assert "saved already" in err.text, f"error beside the name: {err.text!r}"
        assert api_json(p.base, "/v1/boards")["boards"][0]["board"]["sidecut_radius_m"] == 10
        # saved again, the overwrite confirmed: the saved board is this one now
        p.set("/boards/0/sidecut_radius_m", "12")
        p.click(By.CSS_SELECTOR, "button[data-save-board='0']")
        p.wait.until(ec.alert_is_present()).accept()
        p.wait.until(lambda d: "overwritten" in p.text_of("library-status"))
        boards = api_json(p.base, "/v1/boards")["boards"]
        assert [b["name"] for b in boards] == ["R10"] and boards[0]["board"]["sidecut_radius_m"] == 12, boards
        assert not p.error_of("/boards/0/name").is_displayed(), "the refusal stayed beside the name"
        errors = console_errors(d, REFUSED_BOARD)
        assert not errors, f"console errors: {errors}"
        # a study of 8 runs (one worker: about a second each), cancelled while the first runs
        p.set("/name", "browser-cancel")
        p.set("/bed_count", "4")
        d.find_element(By.ID, "submit-study").click()
        p.wait.until(lambda d: re.match(r".*#/studies/\d+$", d.current_url))
        p.wait.until(lambda d: p.study_badge() in ("queued", "running"))
        p.wait.until(ec.element_to_be_clickable((By.ID, "study-cancel"))).click()
        assert p.wait_study_done(60) == "cancelled", f"the cancelled study ended {p.study_badge()}"
        p.shot("1280-study-cancelled")
        # a new design from the saved board and from a past study's board
        p.load("#/design")
        p.click(By.ID, "reset-form")
        p.click(By.CSS_SELECTOR, "#board-library > summary")
        p.wait.until(lambda d: p.texts("#saved-boards option") == ["R10"])
        # renamed in place: the same id under the new name
        saved_id = api_json(p.base, "/v1/boards")["boards"][0]["id"]
        p.click(By.ID, "rename-saved-board")
        prompt = p.wait.until(ec.alert_is_present())
        prompt.send_keys("R12")
        prompt.accept()
        p.wait.until(lambda d: p.texts("#saved-boards option") == ["R12"])
        assert "renamed" in p.text_of("library-status"), p.text_of("library-status")
        boards = api_json(p.base, "/v1/boards")["boards"]
        assert [(b["id"], b["name"]) for b in boards] == [(saved_id, "R12")], boards
        p.click(By.ID, "add-saved-board")
        assert p.field("/boards/0/name").get_attribute("value") == "R12"
        assert p.field("/boards/0/sidecut_radius_m").get_attribute("value") == "12"
        assert not d.find_elements(By.ID, field_id("/boards/1/name")), "the saved board did not take the first one's place"
        p.set("/boards/0/name", "R12b")  # the form's own: keeps its place when the past one comes in
        past = d.find_element(By.ID, "past-study-id")
        past.clear()
        past.send_keys(tiny_id)
        p.click(By.CSS_SELECTOR, "#past-study-form button[type=submit]")
        p.wait.until(lambda d: p.texts("#past-boards option") == ["R10", "R5"])
        Select(d.find_element(By.ID, "past-boards")).select_by_visible_text("R5")
        p.click(By.ID, "add-past-board")
        assert p.field("/boards/0/name").get_attribute("value") == "R12b"
        assert p.field("/boards/1/name").get_attribute("value") == "R5"
        assert p.field("/boards/1/sidecut_radius_m").get_attribute("value") == "5"
        p.shot("1280-design-from-boards")
        # the saved board deleted from the page
        p.click(By.ID, "delete-saved-board")
        p.wait.until(ec.alert_is_present()).accept()
        p.wait.until(lambda d: "deleted" in p.text_of("library-status"))
        assert api_json(p.base, "/v1/boards")["boards"] == [], "the board is still saved"
        errors = console_errors(d)
        assert not errors, f"console errors: {errors}"
    finally:
        d.quit()


def phone(args, base):
    d = make_driver(args, 390, 844)
    try:
        p = Page(d, base, args.artifacts)
        p.load()  # a new tab: the form starts fresh
        assert d.execute_script("return document.documentElement.scrollWidth") <= 390, "the design page scrolls sideways"
        p.open_groups()
        p.set("/name", "browser-phone")
        for pointer, value in TINY.items():
            p.set(pointer, value)
        p.set("/boards/0/sidecut_radius_m", "10")
        add = d.find_element(By.XPATH, "//button[normalize-space()='Add a board']")
        d.execute_script("arguments[0].scrollIntoView({block: 'center'})", add)
        add.click()
        p.set("/boards/1/sidecut_radius_m", "7")
        p.click(By.CSS_SELECTOR, "#board-library > summary")
        p.assert_fits("the design page")
        p.shot("390-design")
        # keyboard alone: from the top of the page, Tab to the submit button and press Enter
        d.find_element(By.TAG_NAME, "body").click()
        d.execute_script("document.activeElement.blur(); window.scrollTo(0, 0)")
        active = None
        for _ in range(400):
            webdriver.ActionChains(d).send_keys(Keys.TAB).perform()
            active = d.switch_to.active_element
            if active.get_attribute("id") == "submit-study":
                break
        assert active is not None and active.get_attribute("id") == "submit-study", "Tab never reached the submit button"
        webdriver.ActionChains(d).send_keys(Keys.ENTER).perform()
        p.wait.until(lambda d: re.match(r".*#/studies/\d+$", d.current_url))
        study_id = d.current_url.rsplit("/", 1)[1]
        status = p.wait_study_done()
        assert status == "succeeded", f"study ended {status}"
        p.check_results(boards=2)
        assert d.execute_script("return document.documentElement.scrollWidth") <= 390, "the study page scrolls sideways"
        p.assert_fits("the study page")
        p.shot("390-study-done")
        # the past studies as the server lists them: the other browser's studies too, newest first
        p.load("#/studies")
        p.wait.until(ec.element_to_be_clickable((By.CSS_SELECTOR, f"#studies-list a[href='#/studies/{study_id}']")))
        assert not p.texts("#studies-list p.hint"), f"the page fell back: {p.texts('#studies-list p.hint')}"
        names = p.texts("#studies-list tbody tr td:nth-child(2)")
        assert names == ["browser-phone", "browser-cancel", "browser-tiny"], f"listed {names}"
        statuses = p.texts("#studies-list tbody tr td:nth-child(3)")
        assert statuses == ["succeeded", "cancelled", "succeeded"], f"statuses {statuses}"
        counts = p.texts("#studies-list tbody tr td:nth-child(5)")
        assert counts[0] == counts[2] == "2 runs: 2 succeeded", f"counts {counts}"
        assert re.fullmatch(r"8 runs: (\d succeeded, )?\d cancelled", counts[1]), f"the cancelled study's counts {counts[1]}"
        assert d.execute_script("return document.documentElement.scrollWidth") <= 390, "the list scrolls sideways"
        p.assert_fits("the list of studies")
        p.shot("390-studies")
        # filtered by name: only the cancelled study; deleted from its page, it leaves the list
        p.set_filter("cancel")
        p.wait.until(lambda d: p.texts("#studies-list tbody tr td:nth-child(2)") == ["browser-cancel"])
        cancelled = d.find_element(By.CSS_SELECTOR, "#studies-list tbody a").get_attribute("href").rsplit("/", 1)[1]
        d.find_element(By.CSS_SELECTOR, "#studies-list tbody a").click()
        p.wait.until(lambda d: p.study_badge() == "cancelled")
        p.wait.until(ec.element_to_be_clickable((By.ID, "study-delete"))).click()
        p.wait.until(ec.alert_is_present()).accept()
        p.wait.until(lambda d: d.current_url.endswith("#/studies"))
        p.wait.until(lambda d: "No study matches." in d.find_element(By.ID, "studies-list").text)
        try:
            urllib.request.urlopen(f"{p.base}/v1/studies/{cancelled}")
            raise AssertionError(f"study {cancelled} is still there after its delete")
        except urllib.error.HTTPError as e:
            assert e.code == 404, f"GET the deleted study answered {e.code}"
        # and this one opened again from the whole list
        p.set_filter("")
        link = p.wait.until(ec.element_to_be_clickable((By.CSS_SELECTOR, f"#studies-list a[href='#/studies/{study_id}']")))
        assert p.texts("#studies-list tbody tr td:nth-child(2)") == ["browser-phone", "browser-tiny"]
        link.click()
        p.wait.until(lambda d: p.study_badge() == "succeeded")
        # the sweep form at this width: every box inside the screen
        p.load("#/design")
        p.click(By.CSS_SELECTOR, f"#{field_id('/sweep')} > summary")
        Select(p.field("/sweep/field")).select_by_value("sidecut_radius_m")
        p.click(By.CSS_SELECTOR, f"#{field_id('/sweep/fit')}")
        assert d.execute_script("return document.documentElement.scrollWidth") <= 390, "the sweep form scrolls sideways"
        wide = d.execute_script(
            "return [...document.querySelectorAll('#sweep-fields .field')].filter((f) => f.offsetParent)"
            ".map((f) => f.getBoundingClientRect()).filter((r) => r.left < 0 || r.right > document.documentElement.clientWidth).length")
        assert wide == 0, f"{wide} sweep fields outside the screen"
        d.execute_script("document.getElementById(arguments[0]).scrollIntoView()", field_id("/sweep"))
        p.shot("390-sweep-form")
        errors = console_errors(d)
        assert not errors, f"console errors: {errors}"
    finally:
        d.quit()


def page_ids(p):
    return [int(t) for t in p.texts("#studies-list tbody tr td:first-child")]


def sorted_by(p, sort):
    """Sorts the list on the page; answers the page's ids and the server's for the same sort."""
    Select(p.d.find_element(By.CSS_SELECTOR, "#studies-filter select[name=sort]")).select_by_value(sort)
    p.d.find_element(By.CSS_SELECTOR, "#studies-filter button[type=submit]").click()
    server = api_json(p.base, f"/v1/studies?sort={sort}")["studies"]
    want = [s["id"] for s in server]
    p.wait.until(lambda d: page_ids(p) == want)
    return server


def sweep_box(p, key):
    """The box of a sweep form field (label, control, hint, error)."""
    return p.d.find_element(By.CSS_SELECTOR, f".field[data-pointer='/sweep/{key}']")


def design_sweep(p):
    """A sweep of the sidecut radius from the form: a bad step count is refused
    beside its field, then a list of two values fitted against 1/R runs. Answers
    the study's id, its page open."""
    d = p.d
    p.load("#/design")
    p.click(By.ID, "reset-form")
    p.open_groups()
    p.set("/name", "browser-sweep")
    for pointer, value in TINY.items():
        p.set(pointer, value)
    p.set("/boards/0/name", "S")
    p.click(By.CSS_SELECTOR, f"#{field_id('/sweep')} > summary")
    assert not sweep_box(p, "from").is_displayed(), "the range shows before a field is picked"
    fields = [o.get_attribute("value") for o in Select(p.field("/sweep/field")).options]
    assert "sidecut_radius_m" in fields and "length_m" in fields and "name" not in fields, f"sweepable: {fields}"
    Select(p.field("/sweep/field")).select_by_value("sidecut_radius_m")
    assert "(m)" in sweep_box(p, "from").find_element(By.TAG_NAME, "label").text, "no unit beside from"
    assert not sweep_box(p, "values").is_displayed(), "the list shows in range mode"
    p.set("/sweep/from", "6")
    p.set("/sweep/to", "12")
    p.set("/sweep/steps", "1")
    p.click(By.CSS_SELECTOR, f"#{field_id('/sweep/fit')}")
    sent = json.loads(p.text_of("study-json"))
    assert "boards" not in sent and sent["sweep"] == {
        "board": {"name": "S"}, "field": "sidecut_radius_m", "from": 6, "to": 12, "steps": 1, "fit": "inverse"}, sent
    d.find_element(By.ID, "submit-study").click()
    err = p.wait.until(ec.visibility_of_element_located((By.ID, field_id("/sweep/steps") + "-err")))
    assert "2" in err.text, f"error beside the steps: {err.text!r}"
    assert p.field("/sweep/steps").get_attribute("aria-invalid") == "true"
    assert not p.error_of("/sweep/from").is_displayed(), "an error beside a field the server did not name"
    p.shot("1280-sweep-form-error")
    errors = console_errors(d, REFUSED_STUDY)
    assert not errors, f"console errors: {errors}"
    Select(p.field("/sweep/mode")).select_by_value("list")
    p.set("/sweep/values", "6, 12")
    sent = json.loads(p.text_of("study-json"))
    assert sent["sweep"]["values"] == [6, 12] and "from" not in sent["sweep"], sent
    p.shot("1280-sweep-form")
    d.find_element(By.ID, "submit-study").click()
    p.wait.until(lambda d: re.match(r".*#/studies/\d+$", d.current_url))
    return int(d.current_url.rsplit("/", 1)[1])


def sweep_sort_and_compare(args, base):
    d = make_driver(args, 1280, 900)
    try:
        p = Page(d, base, args.artifacts)
        sweep_id = design_sweep(p)
        assert p.wait_study_done() == "succeeded"
        boards = p.texts("#stats-table tbody th")
        assert boards == ["S6", "S12"], f"the sweep's boards: {boards}"
        assert "1/sidecut_radius_m" in d.find_element(By.ID, "sweep-note").text, "not fitted against 1/R"
        p.wait.until(lambda d: len(p.texts("#sweep-table tbody tr")) >= 1)
        assert d.find_element(By.ID, "sweep-block").is_displayed()
        assert "sidecut_radius_m" in d.find_element(By.ID, "sweep-note").text
        p.wait.until(lambda d: d.execute_script(
            "const f = document.querySelector('#charts figure[data-chart=sweep]');"
            "return !!f && !f.hasAttribute('aria-busy')"))
        drawn = d.execute_script("return [...document.querySelectorAll('#charts figure')].map((f) => !!f.querySelector('img'))")
        if any(drawn[1:]):  # gnuplot is here: the sweep's chart is drawn too
            assert drawn[0], "the sweep chart was not drawn while the others were"
        p.shot("1280-sweep")

        # the list sorted by a metric, each way: the server's order, and the means shown in it
        p.load("#/studies")
        p.wait.until(lambda d: len(page_ids(p)) == 3)
        down = sorted_by(p, "-final_lateral_m")
        assert any("final lateral Y" in h for h in p.texts("#studies-list thead th")), p.texts("#studies-list thead th")
        means = [s["metric"]["mean"] for s in down]
        assert all(m is not None for m in means), f"a succeeded study without its mean: {means}"
        assert means == sorted(means, reverse=True), f"not largest first: {means}"
        shown = p.texts("#studies-list tbody td.metric")
        assert len(shown) == 3 and all(re.search(r"\d", t) for t in shown), f"the means shown: {shown}"
        up = sorted_by(p, "final_lateral_m")
        if len(set(means)) == len(means):
            assert [s["id"] for s in up] == [s["id"] for s in reversed(down)], "ascending is not the reverse"
        p.shot("1280-studies-by-metric")

        # two studies side by side: the phone's and the desktop's
        ids = {s["name"]: s["id"] for s in up}
        a, b = ids["browser-tiny"], ids["browser-phone"]
        for i in (a, b):
            p.click(By.CSS_SELECTOR, f"#studies-list input[data-compare='{i}']")
        p.click(By.ID, "compare-selected")
        p.wait.until(lambda d: d.current_url.endswith(f"#/compare/{a}/{b}"))
        p.wait.until(lambda d: d.execute_script(
            "const c = [...document.querySelectorAll('#compare-columns .study-column')];"
            "return c.length === 2 && c.every((x) => !x.hasAttribute('aria-busy'))"))
        for i in (a, b):
            rows = p.texts(f".study-column[data-study='{i}'] table.stats tbody tr")
            assert len(rows) == 2, f"study {i}: {len(rows)} board rows side by side"
            assert p.texts(f".study-column[data-study='{i}'] table.comparisons tbody tr"), f"study {i}: no comparison"
        p.wait.until(lambda d: d.execute_script(
            "return [...document.querySelectorAll('#compare-columns figure')].every((f) => !f.hasAttribute('aria-busy'))"))
        boxes = d.execute_script(
            "return [...document.querySelectorAll('#compare-columns .study-column')].map((c) => c.getBoundingClientRect().toJSON())")
        assert abs(boxes[0]["top"] - boxes[1]["top"]) < 1 and boxes[1]["left"] >= boxes[0]["right"], f"not side by side: {boxes}"
        p.assert_fits("two studies at 1280 px")
        p.shot("1280-compare")
        d.set_window_size(390, 844)
        p.wait.until(lambda d: d.execute_script("return document.documentElement.clientWidth") <= 390)
        boxes = d.execute_script(
            "return [...document.querySelectorAll('#compare-columns .study-column')].map((c) => c.getBoundingClientRect().toJSON())")
        assert boxes[1]["top"] >= boxes[0]["bottom"] - 1, f"not one above the other at 390 px: {boxes}"
        p.assert_fits("two studies at 390 px")
        p.shot("390-compare")

        # a study opened beside another while it runs: its column follows it to the end, in place
        d.set_window_size(1280, 900)
        doc = tiny_study("browser-live")
        doc["boards"] = [{"name": "L8", "sidecut_radius_m": 8}, {"name": "L14", "sidecut_radius_m": 14}]
        doc["bed_count"] = 3
        doc["compare"] = {"max_bed_count": 3}  # 6 runs, no more beds added
        live = api_json(base, "/v1/studies", doc)["id"]
        d.execute_script("window.sameDocument = true; location.hash = arguments[0]", f"#/compare/{a}/{live}")
        column = f".study-column[data-study='{live}']"

        def live_status():
            return d.execute_script("return document.querySelector(arguments[0])?.dataset.status ?? ''", column)
        p.wait.until(lambda d: live_status() in ("queued", "running"))
        p.shot("1280-compare-running")
        WebDriverWait(d, 120).until(
            lambda d: live_status() == "succeeded" and len(p.texts(f"{column} table.stats tbody tr")) == 2)
        assert d.execute_script("return window.sameDocument === true"), "the page was loaded again"
        assert "6 of 6 runs succeeded" in p.texts(f"{column} .study-status")[0], p.texts(f"{column} .study-status")
        assert len(p.texts(f".study-column[data-study='{a}'] table.stats tbody tr")) == 2
        p.wait.until(lambda d: d.execute_script(
            "return [...document.querySelectorAll('#compare-columns figure')].every((f) => !f.hasAttribute('aria-busy'))"))
        p.shot("1280-compare-live-done")
        errors = console_errors(d)
        assert not errors, f"console errors: {errors}"
    finally:
        d.quit()


def main():
    ap = argparse.ArgumentParser()
    for a in ("--snowdem", "--chromium", "--chromedriver", "--artifacts", "--bed-cache"):
        ap.add_argument(a, required=True)
    args = ap.parse_args()
    os.makedirs(args.artifacts, exist_ok=True)
    os.makedirs(args.bed_cache, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="snowdem-web-") as tmp:
        proc, base = start_server(args, tmp)
        try:
            with urllib.request.urlopen(base + "/") as r:
                assert r.status == 200 and "text/html" in r.headers["Content-Type"]
            desktop(args, base)
            phone(args, base)
            sweep_sort_and_compare(args, base)
        finally:
            proc.terminate()
            proc.wait(timeout=30)
            with open(os.path.join(tmp, "serve.log")) as f:
                log = f.read()
            with open(os.path.join(args.artifacts, "serve.log"), "w") as f:
                f.write(log)
    print("page test: ok; screenshots in", args.artifacts)


if __name__ == "__main__":
    sys.exit(main())
