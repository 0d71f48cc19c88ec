#!/usr/bin/env python3
"""srlv report in a real browser (issue 13): each kind of results folder is made with a tiny budget by
the real commands, turned into report.html by `srlv report`, and rendered by headless Chromium.

Per page:
- no console errors: Chromium's DevTools protocol over --remote-debugging-pipe (one browser for every
  page), collecting Runtime.exceptionThrown, Runtime.consoleAPICalled of type error/assert and
  Log.entryAdded of level error (network, security, rendering). The protocol is used rather than
  --enable-logging=stderr because the stderr log mixes the page's console with Chromium's own
  diagnostics (D-Bus, GPU, sandbox) in a format that changes between versions, while the protocol's
  events are structured and name their source;
- every image decodes (HTMLImageElement.decode() resolves) with a non-zero natural size, and is
  embedded (a data: URL: the page needs no network);
- the tables hold the figures of the JSON beside them: the DOM as the browser built it (the
  protocol's document.documentElement.outerHTML, which is what `chromium --dump-dom` prints; the two
  compared once, on the campaign page, as --dump-dom costs a browser start per page), every cell that names a JSON pointer (data-json, in a table naming its file in data-source)
  compared with that file's value, to half a unit of the last digit shown (the page rounds, nothing
  else may differ); "yes"/"no" against booleans;
- a screenshot kept as the test's artifact (ARTIFACT_DIR/NAME.png);
- the failure cases say what went wrong: a failed campaign (no feasible design), a design whose first
  stage does not land, an empty study.
The render time of each page (navigation to the load event) is printed, not asserted.

usage: report_browser_test.py SRLV EXAMPLES_DIR ARTIFACT_DIR
"""
import base64
import fcntl
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from srlv_test import check, exit_with_failures

srlv, examples, artifacts = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])


def run(*args, ok=(0,)):
    started = time.monotonic()
    p = subprocess.run([srlv, *map(str, args)], capture_output=True, text=True, timeout=300)
    print(f"  srlv {args[0]} {Path(str(args[-1])).name if args[0] == 'report' else ''}: {time.monotonic() - started:.1f} s", flush=True)
    if p.returncode not in ok:
        sys.exit(f"srlv {' '.join(map(str, args))} exited {p.returncode}: {p.stderr[-2000:]}")
    return p


def chromium_binary():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("chromium is not installed (scripts/install-deps.sh installs Debian's chromium)")


CHROMIUM = chromium_binary()
BASE_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
              "--disable-extensions", "--disable-background-networking", "--disable-sync", "--mute-audio"]


class Browser:
    """Headless Chromium driven over --remote-debugging-pipe: messages are JSON, NUL-terminated,
    written to the browser's fd 3 and read from its fd 4."""

    def __init__(self, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()
        # The child's fds 3 and 4, put in place between fork and exec (moved above 10 first, so that
        # neither overwrites the other); close_fds=False, or Popen would close them after.
        def place():
            r = fcntl.fcntl(to_browser_r, fcntl.F_DUPFD, 10)
            w = fcntl.fcntl(from_browser_w, fcntl.F_DUPFD, 10)
            os.dup2(r, 3)
            os.dup2(w, 4)
        self.process = subprocess.Popen([CHROMIUM, *BASE_FLAGS, "--remote-debugging-pipe", f"--user-data-dir={profile}",
                                         "--window-size=1280,1600", "about:blank"],
                                        stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                        preexec_fn=place, close_fds=False)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def _read(self, deadline):
        while b"\0" not in self.buffer:
            if time.monotonic() > deadline:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self.from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed its pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=30):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            answer = self._read(deadline)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise RuntimeError(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def wait_event(self, method, session, timeout=30):
        deadline = time.monotonic() + timeout
        for i, e in enumerate(self.events):
            if e.get("method") == method and e.get("sessionId") == session:
                return self.events.pop(i)
        while True:
            e = self._read(deadline)
            if e.get("method") == method and e.get("sessionId") == session:
                return e
            self.events.append(e)

    def close(self):
        try:
            self.send("Browser.close", timeout=5)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()


def console_errors(events, session):
    errors = []
    for e in events:
        if e.get("sessionId") != session:
            continue
        m, p = e.get("method"), e.get("params", {})
        if m == "Runtime.exceptionThrown":
            errors.append("exception: " + p.get("exceptionDetails", {}).get("text", "?"))
        elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            errors.append("console." + p["type"] + ": " + " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", [])))
        elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            errors.append(f"log ({p['entry'].get('source')}): {p['entry'].get('text')}")
    return errors


IMAGES_JS = """(async () => {
  const out = [];
  for (const img of document.images) {
    let decoded = true;
    try { await img.decode(); } catch (e) { decoded = false; }
    out.push({decoded, w: img.naturalWidth, h: img.naturalHeight, data: img.src.startsWith('data:image/svg+xml;base64,'), alt: img.alt});
  }
  const external = [...document.querySelectorAll('[src],link[href],script')].filter(e => e.tagName === 'SCRIPT' || /^https?:/.test(e.getAttribute('src') || e.getAttribute('href') || '')).length;
  return JSON.stringify({images: out, external, text: document.body.innerText});
})()"""


def render(browser, page, name):
    """Loads the page in a new tab: console errors, images, visible text, the screenshot, the time."""
    target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
    session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for domain in ("Page.enable", "Runtime.enable", "Log.enable"):
        browser.send(domain, session=session)
    started = time.monotonic()
    browser.send("Page.navigate", {"url": page.resolve().as_uri()}, session=session)
    browser.wait_event("Page.loadEventFired", session, timeout=60)
    load_s = time.monotonic() - started
    result = browser.send("Runtime.evaluate", {"expression": IMAGES_JS, "awaitPromise": True, "returnByValue": True}, session=session)
    state = json.loads(result["result"]["value"])
    # The DOM without the images' data (checked above), which would only slow its transfer.
    dom = browser.send("Runtime.evaluate", {"expression": "(() => { const c = document.documentElement.cloneNode(true); "
                                            "c.querySelectorAll('img').forEach(i => i.removeAttribute('src')); return c.outerHTML; })()",
                                            "returnByValue": True}, session=session)["result"]["value"]
    # The first screen of the page (its verdicts and first tables) as the artifact: a whole-page
    # capture costs seconds per page.
    shot = browser.send("Page.captureScreenshot", {"format": "png"}, session=session, timeout=60)
    (artifacts / f"{name}.png").write_bytes(base64.b64decode(shot["data"]))
    errors = console_errors(browser.events, session)
    browser.send("Target.closeTarget", {"targetId": target})
    return load_s, state, errors, dom


class Cells(html.parser.HTMLParser):
    """The cells of the tables that name their JSON source: (source, pointer, text)."""

    def __init__(self):
        super().__init__()
        self.source, self.cell, self.text, self.cells = None, None, "", []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table":
            self.source = a.get("data-source")
        elif tag == "td" and self.source and a.get("data-json") is not None:
            self.cell, self.text = a["data-json"], ""

    def handle_data(self, data):
        if self.cell is not None:
            self.text += data

    def handle_endtag(self, tag):
        if tag == "td" and self.cell is not None:
            self.cells.append((self.source, self.cell, self.text.strip()))
            self.cell = None
        elif tag == "table":
            self.source = None


def resolve(document, pointer):
    for token in pointer.split("/")[1:]:
        token = token.replace("~1", "/").replace("~0", "~")
        document = document[int(token)] if isinstance(document, list) else document[token]
    return document


def table_cells(dom):
    parser = Cells()
    parser.feed(dom)
    return parser.cells


def dump_dom(page):
    return subprocess.run([CHROMIUM, *BASE_FLAGS, "--dump-dom", page.resolve().as_uri()], capture_output=True, text=True, timeout=120).stdout


def check_tables(dom, page, name, minimum):
    check("</html>" in dom, f"{name}: the browser gave no document")
    cells = table_cells(dom)
    documents = {}
    for source, pointer, text in cells:
        if source not in documents:
            documents[source] = json.loads((page.parent / source).read_text())
        value = resolve(documents[source], pointer)
        if isinstance(value, bool):
            check(text == ("yes" if value else "no"), f"{name}: {source}{pointer} is {value}, the page says {text!r}")
            continue
        decimals = len(text.split(".")[1]) if "." in text else 0
        try:
            shown = float(text)
        except ValueError:
            check(False, f"{name}: {source}{pointer}: {text!r} is not a number")
            continue
        # Rounded to the digits shown: half a unit of the last one, and a relative 1e-12 for the binary.
        check(abs(shown - value) <= 0.5 * 10 ** -decimals + 1e-12 * abs(value), f"{name}: {source}{pointer} is {value}, the page says {text}")
    check(len(cells) >= minimum, f"{name}: only {len(cells)} table figures name their JSON source (expected at least {minimum})")
    return len(cells)


def with_changes(source, target, replacements, extra=""):
    text = source.read_text()
    for old, new in replacements:
        if old not in text:
            sys.exit(f"{source}: '{old}' not found: the test's edit of the example no longer applies")
        text = text.replace(old, new)
    target.write_text(text + extra)
    return target


work = Path(tempfile.mkdtemp(prefix="srlv-report-"))
artifacts.mkdir(parents=True, exist_ok=True)
try:
    problem = examples / "reference_500kg_rp1.pbtxt"
    design = examples / "reference_500kg_rp1_design.pbtxt"
    # A tiny budget: 2 generations, 40 return improvisations (the folder's contents matter, not the optimum).
    tiny = with_changes(problem, work / "tiny.pbtxt", [("improvisations: 4000", "improvisations: 40")])
    # No feasible design: 50 t of payload for a vehicle whose bounds (Table 6.4) are sized for 500 kg.
    heavy = with_changes(problem, work / "heavy.pbtxt", [("improvisations: 4000", "improvisations: 40"), ("payload_mass_kg: 500", "payload_mass_kg: 50000")])
    # A campaign that finds a feasible design at once: the reference design with its top stage's burn
    # time and the boostback free within +-0.5 s and +-0.2 s of its values (it reaches the orbit and lands).
    feasible = with_changes(design, work / "feasible.pbtxt", [("burn_time_s { value: 496.1 }", "burn_time_s { min: 495.6 max: 496.6 }"),
                                                               ("boostback_time_s { value: 29.71 }", "boostback_time_s { min: 29.5 max: 29.9 }")],
                            extra="\nreuse_optimizer { improvisations: 40 }\n")
    # A design that does not land: the reference design's boostback cut to 1 s, so that the stage falls far downrange.
    crash = work / "no_landing.pbtxt"
    text = design.read_text()
    text, n = re.subn(r"boostback_time_s\s*\{\s*value:\s*[0-9.eE+-]+\s*\}", "boostback_time_s { value: 1 }", text)
    if n != 1:
        sys.exit(f"{design}: no single boostback_time_s {{ value: N }} to change")
    crash.write_text(text)
    study = work / "study.pbtxt"
    study.write_text(f'name: "report-test"\nbase: "{tiny}"\n'
                     'variant { name: "e9" }\n'
                     'variant { name: "e5" set { path: "stage[0].engines" value: "5" } }\n')
    folders = {}
    run("optimize", "--config", feasible, "--out", work / "campaign", "--generations", 2, "--evaluators", 0)
    folders["campaign"] = work / "campaign"
    run("optimize", "--config", heavy, "--out", work / "failed_campaign", "--generations", 2, "--evaluators", 0, ok=(0, 1))
    folders["failed_campaign"] = work / "failed_campaign"
    run("simulate", "--config", design, "--out", work / "simulate")
    folders["simulate"] = work / "simulate"
    run("simulate", "--config", crash, "--out", work / "no_landing")
    folders["no_landing"] = work / "no_landing"
    run("sweep", "--config", design, "--out", work / "sweep")
    folders["sweep"] = work / "sweep"
    run("study", "--config", study, "--out", work / "study", "--generations", 2, "--evaluators", 0)
    folders["study"] = work / "study"
    # srlv study cannot make an empty study (a study file without variants runs its base): the edge of the
    # study.json contract (README) written by hand.
    (work / "empty_study").mkdir()
    (work / "empty_study" / "study.json").write_text(json.dumps({"study": "empty", "variants": []}))
    folders["empty_study"] = work / "empty_study"
    commands = run("--help").stdout
    for command, args in (("sensitivity", ["--config", design]), ("montecarlo", ["--config", design, "--samples", 20, "--seed", 1])):
        if re.search(rf"^\s+{command}\b", commands, re.M):
            run(command, *args, "--out", work / command)
            folders[command] = work / command
        else:
            print(f"NOT TESTED: srlv {command} does not exist in this build")

    expected_kind = {"campaign": "campaign", "failed_campaign": "campaign", "simulate": "simulate", "no_landing": "simulate", "sweep": "sweep",
                     "study": "study", "empty_study": "study", "sensitivity": "sensitivity", "montecarlo": "montecarlo"}
    must_say = {"failed_campaign": ["No feasible design"], "no_landing": ["does NOT land"], "empty_study": ["The study is empty"],
                "campaign": ["A feasible design", "The first stage lands", "Best fitness per island", "Pareto front"],
                "simulate": ["The first stage lands"]}
    # Figures the tables must carry from their JSON (a lower bound: each kind's main table).
    minimum = {"campaign": 40, "failed_campaign": 20, "simulate": 25, "no_landing": 25, "sweep": 3, "study": 10, "empty_study": 0,
               "sensitivity": 10, "montecarlo": 10}
    pages = {}
    for name, folder in folders.items():
        p = run("report", folder)
        page = Path(p.stdout.strip())
        check(page == folder / "report.html" and page.exists(), f"{name}: srlv report printed {p.stdout.strip()!r}, not {folder / 'report.html'}")
        check(f"srlv {expected_kind[name]} report" in page.read_text(), f"{name}: not detected as a {expected_kind[name]} folder")
        pages[name] = page
    check(pages["campaign"].stat().st_size < 2_000_000, f"campaign report is {pages['campaign'].stat().st_size} bytes, not under 2 MB")
    for variant in ("e9", "e5"):
        check((folders["study"] / "variants" / variant / "report.html").exists(), f"study: no report of variant {variant}")
        check(f'href="variants/{variant}/report.html"' in pages["study"].read_text(), f"study: no link to variant {variant}'s report")
    # Every plotted series is in a CSV beside the page.
    for name, page in pages.items():
        for csv in re.findall(r'href="(report/[^"]+\.csv)"', page.read_text()):
            check((page.parent / csv).exists(), f"{name}: {csv} is linked but missing")

    browser = Browser(work / "profile")
    try:
        for name, page in pages.items():
            load_s, state, errors, dom = render(browser, page, name)
            check(not errors, f"{name}: console errors: {errors}")
            images = state["images"]
            bad = [i["alt"] for i in images if not (i["decoded"] and i["w"] > 0 and i["h"] > 0 and i["data"])]
            check(not bad, f"{name}: images that do not decode, have no size or are not embedded: {bad}")
            check(state["external"] == 0, f"{name}: {state['external']} scripts or network references")
            for words in must_say.get(name, []):
                check(words in state["text"], f"{name}: the page does not say '{words}'")
            figures = check_tables(dom, page, name, minimum[name])
            if name == "campaign":
                # The DOM of the protocol session is the one `chromium --dump-dom` prints (its
                # document.documentElement.outerHTML): checked once, as --dump-dom starts a browser per
                # page (6-9 s each on the loaded 2-core machine, against one browser for every page).
                check(table_cells(dump_dom(page)) == table_cells(dom), "campaign: chromium --dump-dom and the DevTools DOM hold different tables")
            print(f"{name}: {len(images)} images, {figures} table figures checked against their JSON, "
                  f"rendered in {load_s:.2f} s, {page.stat().st_size / 1e6:.2f} MB, screenshot {artifacts / (name + '.png')}")
    finally:
        browser.close()
finally:
    shutil.rmtree(work, ignore_errors=True)

exit_with_failures(passed="report browser test: passed")
