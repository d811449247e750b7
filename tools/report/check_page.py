#!/usr/bin/python3
"""Checks the report page DIR/index.html (written by page.py) in a real headless browser.

Usage: check_page.py DIR [--screenshot OUT.png] [--chromium PATH]

Fails when
  - DIR/report.json is not a valid report (the same validation as page.py) or DIR/index.html is
    missing;
  - an image that report.json names is missing, is not a decodable PNG, or is empty (see
    `empty_reason`); a video it names is missing or has no bytes;
  - Debian's chromium, loading the page headless, does not see every panel's anchor, does not
    count as many <img> as report.json names, reports a broken image (the page's own script sets
    data-images-broken on <body> after the load event: an image counts as loaded when it is
    complete and has a natural width) or never sets data-ready;
  - the screenshot of the whole page (1280 px wide) is blank.
Each problem is printed on its own line. Exit status: 0 all good, 1 problems found, 2 usage error
or chromium missing (scripts/install-deps.sh installs it).
"""
import argparse
import html.parser
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image
from scipy import ndimage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import page  # noqa: E402

WIDTH = 1280  # px, browser window width
MAX_HEIGHT = 16384  # px, the tallest screenshot taken (longer pages are cut there)
BUDGET_MS = 10000  # virtual time chromium gives the page to load
TIMEOUT_S = 120  # wall time before a chromium run is abandoned

# Emptiness of a PNG. Colours are compared by their largest channel difference (0-255) to the
# background, the most common colour of the image (transparent pixels are put on white first).
INK_TOLERANCE = 24  # a pixel differing by more is ink
MIN_INK_FRACTION = 0.01  # an image with less ink than this is empty (a uniform image has none)
# An empty axes is a blank, hole-free rectangle enclosed by its frame. For this test, pale pixels
# (grid lines, light fills) count as background, so grid lines do not cut the axes into cells.
PALE_TOLERANCE = 100
MIN_PANEL_FRACTION = 0.02  # enclosed rectangles smaller than this part of the image are ignored
MIN_SCREENSHOT_INK = 0.002  # a page screenshot with less ink than this is blank


def to_rgb(image):
    """RGB array (H x W x 3, int16) of a PIL image, transparency composited on white."""
    rgba = image.convert("RGBA")
    white = Image.new("RGBA", rgba.size, (255, 255, 255, 255))
    return np.asarray(Image.alpha_composite(white, rgba).convert("RGB"), dtype=np.int16)


def distance_to_background(rgb):
    """(H x W) largest channel difference of each pixel to the most common colour, and that colour."""
    packed = (rgb[..., 0].astype(np.int32) << 16) | (rgb[..., 1].astype(np.int32) << 8) | rgb[..., 2]
    colours, counts = np.unique(packed, return_counts=True)
    c = int(colours[np.argmax(counts)])
    background = np.array([c >> 16, (c >> 8) & 255, c & 255], dtype=np.int16)
    return np.abs(rgb - background).max(axis=2), background


def empty_axes(distance):
    """Bounding boxes (x0, y0, x1, y1) of the blank rectangles enclosed by ink: empty axes.

    Background regions (with pale pixels counted as background) that do not touch the image's
    edge are enclosed; one that is at least MIN_PANEL_FRACTION of the image and fills its bounding
    box completely (not one darker pixel inside) is an axes frame with nothing drawn inside. A rectangle lying inside another enclosed
    region's bounding box (a white bar inside an axes, a legend) is part of a plot and ignored.
    """
    labels, n = ndimage.label(distance <= PALE_TOLERANCE)
    if n == 0:
        return []
    h, w = distance.shape
    sizes = np.bincount(labels.ravel(), minlength=n + 1)
    boxes = ndimage.find_objects(labels)
    enclosed = []
    for k, box in enumerate(boxes, start=1):
        y, x = box
        if y.start == 0 or x.start == 0 or y.stop == h or x.stop == w:
            continue  # touches the edge: the figure's own background
        enclosed.append((k, x.start, y.start, x.stop, y.stop))
    empty = []
    for k, x0, y0, x1, y1 in enclosed:
        area = (x1 - x0) * (y1 - y0)
        if area < MIN_PANEL_FRACTION * h * w or sizes[k] != area:
            continue
        inside_other = any(j != k and a0 <= x0 and b0 <= y0 and x1 <= a1 and y1 <= b1
                           for j, a0, b0, a1, b1 in enclosed)
        if not inside_other:
            empty.append((x0, y0, x1, y1))
    return empty


def empty_reason(rgb):
    """Why the image (RGB array) looks empty, or None when it shows something.

    Empty is: less than MIN_INK_FRACTION of the pixels differ (by more than INK_TOLERANCE) from
    the most common colour — a uniform or nearly uniform image; or an axes frame with nothing
    inside (`empty_axes`), as a matplotlib figure whose data failed to plot has.
    """
    distance, background = distance_to_background(rgb)
    ink = float((distance > INK_TOLERANCE).mean())
    colour = "#%02x%02x%02x" % tuple(int(v) for v in background)
    if ink < MIN_INK_FRACTION:
        return (f"nearly uniform: {100 * ink:.2f} % of the pixels differ from its background "
                f"{colour} (at least {100 * MIN_INK_FRACTION:g} % needed)")
    boxes = empty_axes(distance)
    if boxes:
        where = ", ".join(f"x {x0}-{x1}, y {y0}-{y1}" for x0, y0, x1, y1 in boxes)
        return f"{len(boxes)} empty axes (a frame with nothing drawn inside) at {where} px"
    return None


def check_png(path):
    """The problem of one PNG file, or None."""
    if not os.path.isfile(path):
        return "missing"
    try:
        with Image.open(path) as image:
            kind = image.format
            image.load()
            rgb = to_rgb(image)
    except Exception as e:  # PIL raises many kinds for a damaged file
        return f"not a decodable image ({type(e).__name__}: {e})"
    if kind != "PNG":
        return f"not a PNG (it is {kind})"
    return empty_reason(rgb)


class BodyAndIds(html.parser.HTMLParser):
    """The attributes of <body>, every id, and the number of <img> in a dumped DOM."""

    def __init__(self):
        super().__init__()
        self.body, self.ids, self.images = None, set(), 0

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "body" and self.body is None:
            self.body = attrs
        if tag == "img":
            self.images += 1
        if "id" in attrs:
            self.ids.add(attrs["id"])


def find_chromium(explicit):
    if explicit:
        return explicit if shutil.which(explicit) else None
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return None


def run_chromium(chromium, url, extra, height):
    """Runs chromium headless on url with the extra arguments; its stdout."""
    profile = tempfile.mkdtemp(prefix="check-page-chromium-")
    try:
        cmd = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--no-first-run", "--no-default-browser-check", "--disable-extensions",
               "--mute-audio", f"--user-data-dir={profile}", f"--window-size={WIDTH},{height}",
               f"--virtual-time-budget={BUDGET_MS}", *extra, url]
        done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                              timeout=TIMEOUT_S)
        if done.returncode != 0:
            tail = "\n".join(done.stderr.strip().splitlines()[-5:])
            raise RuntimeError(f"chromium exited with {done.returncode}: {tail}")
        return done.stdout
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def check_dom(dom, report):
    """Problems seen in the DOM after load; and the page height the page's script measured."""
    parser = BodyAndIds()
    parser.feed(dom)
    body = parser.body or {}
    problems = []
    if body.get("data-ready") != "1":
        problems.append("page: data-ready is not set on <body> after load (the page's script did not run)")
        return problems, None
    broken = body.get("data-images-broken")
    if broken != "0":
        names = body.get("data-images-broken-src", "")
        problems.append(f"page: {broken} image(s) did not load in the browser: {names}")
    expected = sum(len(p["images"]) for _, p in page.panels(report))
    if body.get("data-images-total") != str(expected) or parser.images != expected:
        problems.append(f"page: {body.get('data-images-total')} images in the page, report.json "
                        f"names {expected} (is index.html older than report.json? run page.py)")
    for _, panel in page.panels(report):
        if panel["id"] not in parser.ids:
            problems.append(f"page: no anchor #{panel['id']} for panel {panel['id']!r} (run page.py)")
    height = body.get("data-page-height", "")
    return problems, int(height) if height.isdigit() else None


def check_files(folder, report):
    """Problems of the images and videos report.json names; the number of images checked."""
    problems, checked = [], 0
    for fig, panel in page.panels(report):
        where = f"figure {fig['id']!r}, panel {panel['id']!r}"
        for path in panel["images"]:
            checked += 1
            problem = check_png(os.path.join(folder, path))
            if problem:
                problems.append(f"{where}: image {path}: {problem}")
        for path in panel.get("videos", []):
            full = os.path.join(folder, path)
            if not os.path.isfile(full) or os.path.getsize(full) == 0:
                problems.append(f"{where}: video {path}: missing or empty")
    return problems, checked


def check_screenshot(chromium, url, height, out):
    """Takes the screenshot to out; the problem if it is blank, or None."""
    run_chromium(chromium, url, ["--run-all-compositor-stages-before-draw", f"--screenshot={out}"],
                 min(max(height, 600), MAX_HEIGHT))
    if not os.path.isfile(out):
        return "screenshot: chromium wrote no file"
    with Image.open(out) as image:
        distance, _ = distance_to_background(to_rgb(image))
    ink = float((distance > INK_TOLERANCE).mean())
    if ink < MIN_SCREENSHOT_INK:
        return f"screenshot: blank ({100 * ink:.3f} % of the pixels differ from the background)"
    return None


def main(argv):
    ap = argparse.ArgumentParser(description="check DIR/index.html in headless chromium")
    ap.add_argument("folder", metavar="DIR")
    ap.add_argument("--screenshot", metavar="OUT.png", help="keep the page's screenshot here")
    ap.add_argument("--chromium", metavar="PATH", help="browser binary (default: chromium or chromium-browser on PATH)")
    args = ap.parse_args(argv[1:])
    chromium = find_chromium(args.chromium)
    if chromium is None:
        print("check_page.py: chromium not found (looked for chromium and chromium-browser on PATH); "
              "install it with scripts/install-deps.sh (Debian package chromium)", file=sys.stderr)
        return 2
    folder = os.path.abspath(args.folder)
    try:
        report = page.load_report(folder)
    except page.ReportError as e:
        print(f"check_page.py: FAILED\n{e}", file=sys.stderr)
        return 1
    index = os.path.join(folder, "index.html")
    if not os.path.isfile(index):
        print(f"check_page.py: FAILED\n{index} is missing (run tools/report/page.py {args.folder})",
              file=sys.stderr)
        return 1
    problems, checked = check_files(folder, report)
    url = pathlib.Path(index).as_uri()
    try:
        dom_problems, height = check_dom(run_chromium(chromium, url, ["--dump-dom"], 900), report)
        problems += dom_problems
        with tempfile.TemporaryDirectory(prefix="check-page-") as tmp:
            out = os.path.abspath(args.screenshot) if args.screenshot else os.path.join(tmp, "page.png")
            shot = check_screenshot(chromium, url, height or 2000, out)
            if shot:
                problems.append(shot)
    except (RuntimeError, subprocess.TimeoutExpired) as e:
        problems.append(f"chromium: {e}")
    if problems:
        print(f"check_page.py: FAILED, {len(problems)} problem(s) in {args.folder}:", file=sys.stderr)
        for p in problems:
            print(f"  {p}", file=sys.stderr)
        return 1
    where = f", screenshot {args.screenshot}" if args.screenshot else ""
    print(f"check_page.py: ok, {len(page.panels(report))} panels, {checked} images checked "
          f"(decodable PNG, not empty, loaded in chromium){where}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
