#!/usr/bin/env python3
"""The plan viewer in a real browser: headless Chromium opens the pages that
`ltl2cbf view` and `ltl2cbf simulate --html` write for every spec, and this
checks that the page's script ran and drew what the plan has (regions by role,
robots, automaton states, problems), that moving the time slider moves the
robots, and that a screenshot is not blank and shows the regions' colours.

Usage: browser_check.py LTL2CBF SPECS_DIR OUT_DIR [CHROMIUM]
"""
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(cmd, timeout=300):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout)
    return r.returncode, r.stdout.decode("utf-8", "replace"), r.stderr.decode("utf-8", "replace")


def chromium_args(chromium, extra):
    return [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--virtual-time-budget=5000", "--user-data-dir=" + os.environ.get("BROWSER_PROFILE", "/tmp/ltl2cbf-chromium")] + extra


def dump_dom(chromium, url):
    code, out, err = run(chromium_args(chromium, ["--dump-dom", url]), timeout=120)
    if code != 0 or "<body" not in out:
        fail("chromium could not render %s (status %d): %s" % (url, code, err[-500:]))
    return out


def png_pixels(path):
    """RGB(A) rows of an 8-bit PNG (what Chromium writes), without libraries."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, width, height, channels = 8, b"", 0, 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            if depth != 8 or ctype not in (2, 6):
                fail("unexpected PNG format (depth %d, colour type %d)" % (depth, ctype))
            channels = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(height):
        f = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - channels] if x >= channels else 0
            b = prev[x]
            c = prev[x - channels] if x >= channels else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, channels, rows


def colour_share(path, predicate):
    width, height, channels, rows = png_pixels(path)
    hits = total = 0
    for row in rows[::2]:
        for x in range(0, width * channels, channels * 2):
            total += 1
            if predicate(row[x], row[x + 1], row[x + 2]):
                hits += 1
    return hits / max(total, 1)


def count(pattern, text):
    return len(re.findall(pattern, text))


def check_page(chromium, page, mission, with_run, slider=False):
    dom = dump_dom(chromium, "file://" + page)
    if 'data-rendered="yes"' not in dom:
        fail(page + ": the page's script did not finish")
    regions = mission["regions"]
    drawn = count(r'<path class="region"', dom)
    if drawn != len([r for r in regions if r["outline"]]):
        fail("%s: %d regions drawn, the mission has %d" % (page, drawn, len(regions)))
    for role in ("goal", "avoid", "free"):
        want = len([r for r in regions if r["role"] == role and r["outline"]])
        got = count(r'<path class="region" data-role="%s"' % role, dom)
        if got != want:
            fail("%s: %d %s regions drawn, expected %d" % (page, got, role, want))
    if count(r'<g class="robot"', dom) != len(mission["agents"]):
        fail(page + ": not every robot is drawn")
    if count(r'<circle class="body"', dom) != len(mission["agents"]):
        fail(page + ": not every robot has its body")
    if count(r'<tr class="problem', dom) != len(mission["problems"]):
        fail(page + ": the problem list is incomplete")
    states = 0
    for a in mission["automata"]:
        if a["svg"]:
            states += a["states"]  # the initial arrow's invisible source is not drawn
    if count(r'<g id="node\d+" class="node"', dom) != states:
        fail("%s: %d automaton states drawn, expected %d" % (page, count(r'<g id="node\d+" class="node"', dom), states))
    if with_run:
        if count(r'<polyline class="trajectory"', dom) != len(mission["agents"]):
            fail(page + ": trajectories missing")
        if count(r'<polyline class="h"', dom) != len(mission["propositions"]):
            fail(page + ": not every barrier value is plotted")
        if count(r'<rect class="phase"', dom) != len(mission["run"]["switches"]):
            fail(page + ": the timeline does not show every problem switch")
        if count(r'<circle class="event"', dom) != len(mission["run"]["events"]):
            fail(page + ": status events not marked")
        replans = mission["run"]["replans"]
        if count(r'<line class="replan"', dom) != len(replans) or count(r'<li data-ok=', dom) != len(replans):
            fail(page + ": the replans are not each marked on the timeline and listed")
    if with_run and slider:
        # The slider moves the robots: the bodies are elsewhere at the last frame.
        last = len(mission["run"]["t"]) - 1
        later = dump_dom(chromium, "file://" + page + "#frame=%d" % last)
        if 'data-frame="%d"' % last not in later:
            fail(page + ": the slider did not go to the last frame")
        bodies = lambda d: re.findall(r'<circle class="body"[^>]*cx="([-0-9.e]+)" cy="([-0-9.e]+)"', d)
        if bodies(dom) == bodies(later):
            fail(page + ": moving the slider did not move the robots")
        # Hovering a problem lights up its lasso edges (#problem=J does what the hover does).
        want = sum(len(a["problem_edges"][0]) for a in mission["automata"] if a["svg"])
        linked = dump_dom(chromium, "file://" + page + "#problem=0")
        if count(r'class="edge linked"', linked) != want:
            fail("%s: %d automaton edges linked to R1, expected %d" % (page, count(r'class="edge linked"', linked), want))
        # Play runs the animation (the browser's virtual time lets its timer fire).
        playing = dump_dom(chromium, "file://" + page + "#play")
        frame = re.search(r'data-frame="(\d+)"', playing)
        if not frame or int(frame.group(1)) == 0 or bodies(playing) == bodies(dom):
            fail(page + ": play did not move the robots")
    return dom


# The specs whose pages are opened a second time at their last frame (each
# opening is a browser start: the whole list would double the test's time).
SLIDER_SPECS = {"paper", "paper_unicycles", "patrol8", "five_robots", "wall_opening", "coverage100"}


def page_data(page):
    text = open(page, encoding="utf-8").read()
    m = re.search(r'<script type="application/json" id="data">(.*?)</script>', text, re.S)
    if not m:
        fail(page + ": no data in the page")
    if re.search(r'(src|href)="https?:', text):
        fail(page + ": the page loads something from the network")
    return json.loads(m.group(1).replace("<\\/", "</"))


def main():
    ltl2cbf, specs, out = sys.argv[1:4]
    chromium = sys.argv[4] if len(sys.argv) > 4 and sys.argv[4] else shutil.which("chromium")
    if not chromium or not os.path.exists(chromium):
        fail("chromium not found: the set-up commands install Debian's chromium")
    os.makedirs(out, exist_ok=True)
    names = sorted(f[:-4] for f in os.listdir(specs) if f.endswith(".ltl"))
    checked = 0
    for name in names:
        spec = os.path.join(specs, name + ".ltl")
        plain = os.path.join(out, name + ".html")
        code, _, err = run([ltl2cbf, "view", spec, "-o", plain])
        if code != 0:
            # The specs that are meant not to compile: view fails as check does.
            check_code, _, check_err = run([ltl2cbf, "check", spec])
            if check_code != 0 and code == 1 and err == check_err:
                print("ok %s: refused as by check" % name)
                continue
            fail("ltl2cbf view %s: %s" % (spec, err))
        check_page(chromium, plain, page_data(plain), False)
        with_run = os.path.join(out, name + "_run.html")
        code, _, err = run([ltl2cbf, "simulate", spec, "--cycles", "1", "--html", with_run])
        if not os.path.exists(with_run):
            fail("ltl2cbf simulate %s --html wrote nothing: %s" % (spec, err))
        check_page(chromium, with_run, page_data(with_run), True, name in SLIDER_SPECS)
        checked += 1
        print("ok %s: viewer with and without a run" % name)
    if checked < 10:
        fail("only %d specs were viewed" % checked)
    # A run that replans (docs/replanning.md): each replan marked and listed
    # with the lasso before and after, the new plan's problems on the timeline.
    replan_dir = os.path.join(specs, "..", "tests", "replan")
    replanned = os.path.join(out, "two_doors_replanned.html")
    code, _, err = run([ltl2cbf, "simulate", os.path.join(replan_dir, "two_doors.ltl"), "--cycles", "1",
                        "--events", os.path.join(replan_dir, "two_doors.events"), "--html", replanned])
    if code != 0:
        fail("ltl2cbf simulate two_doors --events: " + err)
    data = page_data(replanned)
    if len(data["run"]["replans"]) != 1 or "!r1.DoorLow" not in data["run"]["replans"][0]["to"]:
        fail(replanned + ": the replan or its new lasso is missing")
    dom = check_page(chromium, replanned, data, True)
    if "3 block DoorLow: replanned in" not in dom or 'data-plan="1"' not in dom:
        fail(replanned + ": the timeline does not show the replan and the new plan's problems")
    print("ok two_doors with a replan: marked, listed, the new plan's problems on the timeline")
    # A screenshot of the paper's page with its run: not blank, the goal
    # regions' green and the avoided region's red present.
    paper = os.path.join(out, "paper_unicycles_run.html")
    shot = os.path.join(out, "paper_unicycles.png")
    code, _, err = run(chromium_args(chromium, ["--window-size=1400,1100", "--screenshot=" + shot, "file://" + paper + "#frame=200"]))
    if code != 0 or not os.path.exists(shot):
        fail("no screenshot: " + err[-500:])
    blank = colour_share(shot, lambda r, g, b: r > 245 and g > 245 and b > 245)
    green = colour_share(shot, lambda r, g, b: g > r + 30 and g > b + 30)
    red = colour_share(shot, lambda r, g, b: r > g + 60 and r > b + 60)
    if blank > 0.97:
        fail("the screenshot is blank (%.1f %% white)" % (100 * blank))
    if green < 0.005 or red < 0.001:
        fail("the screenshot lacks the regions' colours (green %.2f %%, red %.2f %%)" % (100 * green, 100 * red))
    print("ok screenshot %s: %.1f %% white, %.2f %% green, %.2f %% red" % (shot, 100 * blank, 100 * green, 100 * red))


if __name__ == "__main__":
    main()
