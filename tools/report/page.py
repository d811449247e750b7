#!/usr/bin/python3
"""Writes DIR/index.html, the reproduction report page, from DIR/report.json.

Usage: page.py DIR

report.json is written by `sarnwalk reproduce --out DIR`; its format ("sarnwalk-report/1") is
described in docs/report.md. The page is self-contained: the CSS and the one small script are
inline, images and videos are linked relative to DIR, nothing is fetched from the network, so the
folder can be copied or archived as it is.

The input is validated first: every problem (a missing field, a wrong type, an unknown verdict, an
unsafe path) is printed with the figure and panel it belongs to, the exit status is 1 and nothing
is written. On success DIR/index.html is replaced atomically (temporary file, then rename).
Exit status: 0 written, 1 invalid report.json, 2 usage error or unreadable DIR/report.json.
"""
import html
import json
import os
import re
import sys
import tempfile
import urllib.parse

FORMAT = "sarnwalk-report/1"
MODES = ("full", "quick")
# verdict -> CSS class of its badge (green, amber, red)
VERDICTS = {"reproduced": "ok", "partly": "partial", "not reproduced": "fail"}
ID_PATTERN = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")  # usable as an HTML anchor as it is
IMAGE_SUFFIXES = (".png",)
VIDEO_SUFFIXES = (".mp4", ".webm")

TOP_FIELDS = {"format": str, "title": str, "mode": str, "command": str, "provenance": dict,
              "figures": list}
FIGURE_FIELDS = {"id": str, "title": str, "panels": list}
PANEL_FIELDS = {"id": str, "title": str, "paper": str, "measured": str, "numbers": dict,
                "verdict": str, "reason": str, "command": str, "images": list}
PANEL_OPTIONAL = {"videos": list, "tables": list}
TABLE_FIELDS = {"caption": str, "columns": list, "rows": list}
PROVENANCE_KEYS = ("sarnwalk", "mujoco")
TYPE_NAMES = {str: "a string", dict: "an object", list: "a list"}


class ReportError(Exception):
    """report.json is unusable; the message lists every problem, one a line."""


def _check_fields(obj, where, required, optional, errors):
    """Appends to errors each missing, mistyped, empty or unknown field of the object obj."""
    if not isinstance(obj, dict):
        errors.append(f"{where}: must be an object, got {type(obj).__name__}")
        return False
    for name, kind in {**required, **optional}.items():
        if name not in obj:
            if name in required:
                errors.append(f"{where}: missing field '{name}'")
        elif not isinstance(obj[name], kind):
            errors.append(f"{where}: field '{name}' must be {TYPE_NAMES[kind]}, "
                          f"got {type(obj[name]).__name__}")
        elif kind is str and not obj[name].strip():
            errors.append(f"{where}: field '{name}' is empty")
    for name in obj:
        if name not in required and name not in optional:
            errors.append(f"{where}: unknown field '{name}' (known: {', '.join({**required, **optional})})")
    return True


def _check_path(path, where, field, suffixes, errors):
    """A link inside DIR: relative, no '..', no URL scheme, one of the suffixes."""
    if not isinstance(path, str) or not path:
        errors.append(f"{where}: every entry of '{field}' must be a non-empty string, got {path!r}")
        return
    parts = path.split("/")
    if path.startswith("/") or "\\" in path or ".." in parts or ":" in parts[0] or "" in parts:
        errors.append(f"{where}: '{field}' entry {path!r} must be a relative path inside the "
                      "report folder (no leading '/', no '..', no URL)")
    elif not path.lower().endswith(suffixes):
        errors.append(f"{where}: '{field}' entry {path!r} must end with {' or '.join(suffixes)}")


def _check_table(table, where, errors):
    if not _check_fields(table, where, TABLE_FIELDS, {}, errors):
        return
    columns, rows = table.get("columns"), table.get("rows")
    if isinstance(columns, list) and (not columns or not all(isinstance(c, str) for c in columns)):
        errors.append(f"{where}: 'columns' must be a non-empty list of strings")
    if not isinstance(columns, list) or not isinstance(rows, list):
        return
    for r, row in enumerate(rows):
        if not isinstance(row, list) or len(row) != len(columns):
            errors.append(f"{where}: row {r + 1} must be a list of {len(columns)} cells "
                          f"(one per column), got {json.dumps(row)}")
        elif not all(cell is None or isinstance(cell, (str, int, float)) for cell in row):
            errors.append(f"{where}: row {r + 1} cells must be strings, numbers, booleans or null")


def _check_panel(panel, where, errors):
    if not _check_fields(panel, where, PANEL_FIELDS, PANEL_OPTIONAL, errors):
        return
    verdict = panel.get("verdict")
    if isinstance(verdict, str) and verdict not in VERDICTS:
        errors.append(f"{where}: field 'verdict' is {verdict!r}; valid: {', '.join(VERDICTS)}")
    for field, suffixes in (("images", IMAGE_SUFFIXES), ("videos", VIDEO_SUFFIXES)):
        if isinstance(panel.get(field), list):
            for path in panel[field]:
                _check_path(path, where, field, suffixes, errors)
    if isinstance(panel.get("tables"), list):
        for t, table in enumerate(panel["tables"]):
            _check_table(table, f"{where}, table {t + 1}", errors)


def _label(obj, kind, index):
    """'figure 'fig7'' when the object has a usable id, else 'figure #2'."""
    if isinstance(obj, dict) and isinstance(obj.get("id"), str) and obj["id"]:
        return f"{kind} '{obj['id']}'"
    return f"{kind} #{index + 1}"


def _check_id(obj, where, seen, errors):
    ident = obj.get("id") if isinstance(obj, dict) else None
    if not isinstance(ident, str) or not ident:
        return
    if not ID_PATTERN.match(ident):
        errors.append(f"{where}: id {ident!r} may hold only letters, digits, '_', '.' and '-' "
                      "(it is the panel's anchor in the page)")
    elif ident in seen:
        errors.append(f"{where}: id {ident!r} is used twice (figure and panel ids must be unique)")
    seen.add(ident)


def validate(report):
    """Returns the list of problems of the parsed report.json (empty when it is usable)."""
    errors = []
    if not _check_fields(report, "report.json", TOP_FIELDS, {}, errors):
        return errors
    if isinstance(report.get("format"), str) and report["format"] != FORMAT:
        errors.append(f"report.json: field 'format' is {report['format']!r}; this page reads {FORMAT!r}")
    if isinstance(report.get("mode"), str) and report["mode"] not in MODES:
        errors.append(f"report.json: field 'mode' is {report['mode']!r}; valid: {', '.join(MODES)}")
    provenance = report.get("provenance")
    if isinstance(provenance, dict):
        for key in PROVENANCE_KEYS:
            if key not in provenance:
                errors.append(f"report.json: provenance: missing field '{key}'")
        for key, value in provenance.items():
            if not isinstance(value, (str, int, float)) or value == "":
                errors.append(f"report.json: provenance: field '{key}' must be a non-empty string")
    figures = report.get("figures")
    if isinstance(figures, list) and not figures:
        errors.append("report.json: field 'figures' is empty")
    seen = set()
    for f, figure in enumerate(figures if isinstance(figures, list) else []):
        fwhere = _label(figure, "figure", f)
        _check_id(figure, fwhere, seen, errors)
        if not _check_fields(figure, fwhere, FIGURE_FIELDS, {}, errors):
            continue
        panels = figure.get("panels")
        if isinstance(panels, list) and not panels:
            errors.append(f"{fwhere}: field 'panels' is empty")
        for p, panel in enumerate(panels if isinstance(panels, list) else []):
            pwhere = f"{fwhere}, {_label(panel, 'panel', p)}"
            _check_id(panel, pwhere, seen, errors)
            _check_panel(panel, pwhere, errors)
    return errors


def load_report(folder):
    """The validated report of DIR/report.json; ReportError listing every problem otherwise."""
    path = os.path.join(folder, "report.json")
    try:
        with open(path, encoding="utf-8") as f:
            report = json.load(f)
    except OSError as e:
        raise ReportError(f"cannot read {path}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise ReportError(f"{path} is not JSON: {e}") from e
    errors = validate(report)
    if errors:
        raise ReportError("\n".join(errors))
    return report


def panels(report):
    """(figure, panel) pairs in page order."""
    return [(fig, panel) for fig in report["figures"] for panel in fig["panels"]]


# ---------------------------------------------------------------------------------------------
# HTML

CSS = """
:root { --ink: #1f2328; --muted: #59636e; --rule: #d1d9e0; --soft: #f6f8fa; --link: #0550ae; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--ink); background: #fff;
  font: 16px/1.55 system-ui, -apple-system, "Segoe UI", Roboto, "Noto Sans", "Liberation Sans",
        "DejaVu Sans", sans-serif; }
main { max-width: 68rem; margin: 0 auto; padding: 2rem 1.5rem 4rem; }
h1 { font-size: 1.75rem; line-height: 1.25; margin: 0 0 1rem; }
h2 { font-size: 1.35rem; margin: 2.5rem 0 1rem; padding-bottom: .3rem; border-bottom: 1px solid var(--rule); }
h3 { font-size: 1.1rem; margin: 0 0 .75rem; }
a { color: var(--link); text-decoration: none; } a:hover { text-decoration: underline; }
code, pre { font: .875em/1.45 ui-monospace, "SFMono-Regular", "DejaVu Sans Mono", Menlo, Consolas, monospace; }
dl.meta { display: grid; grid-template-columns: max-content 1fr; gap: .3rem 1rem; margin: 0 0 1rem; }
dl.meta dt { color: var(--muted); } dl.meta dd { margin: 0; }
.counts { margin: 1rem 0 0; color: var(--muted); }
.counts .badge { margin-right: .25rem; }
table { border-collapse: collapse; width: 100%; font-size: .925rem; }
th, td { text-align: left; vertical-align: top; padding: .45rem .6rem; border-bottom: 1px solid var(--rule); }
th { background: var(--soft); font-weight: 600; border-bottom: 2px solid var(--rule); }
th.num, td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
table.summary td:nth-child(1) { white-space: nowrap; }
table.summary td:nth-child(5) { white-space: nowrap; }
.badge { display: inline-block; padding: .08rem .55rem; border-radius: 1rem; font-size: .8rem;
  font-weight: 600; white-space: nowrap; border: 1px solid; }
.badge.ok { color: #116329; background: #dafbe1; border-color: #4ac26b; }
.badge.partial { color: #7d4e00; background: #fff8c5; border-color: #d4a72c; }
.badge.fail { color: #a40e26; background: #ffebe9; border-color: #ff8182; }
.badge.mode { color: var(--muted); background: var(--soft); border-color: var(--rule); }
section.figure { margin-top: 3rem; }
article.panel { margin: 0 0 2rem; padding: 1.25rem 1.5rem; border: 1px solid var(--rule); border-radius: 6px; }
article.panel:target { border-color: var(--link); box-shadow: 0 0 0 3px #ddf4ff; }
.anchor { color: var(--muted); font-weight: 400; margin-left: .4rem; }
dl.claims { display: grid; grid-template-columns: 6.5rem 1fr; gap: .35rem 1rem; margin: 0 0 .9rem; }
dl.claims dt { font-weight: 600; } dl.claims dd { margin: 0; }
p.verdict { margin: 0 0 1rem; }
.images { display: flex; flex-wrap: wrap; gap: 1rem; margin: 1rem 0; }
.images figure { margin: 0; flex: 1 1 28rem; max-width: 100%; }
.images img, video { display: block; max-width: 100%; height: auto; border: 1px solid var(--rule); border-radius: 4px; }
.images figcaption, figure.videos figcaption { font-size: .8rem; color: var(--muted); margin-top: .25rem; }
img.broken { min-height: 4rem; min-width: 12rem; outline: 2px solid #cf222e; }
figure.videos { margin: 1rem 0; }
figure.table { margin: 1rem 0; overflow-x: auto; }
figure.table table { width: auto; min-width: 50%; }
figure.table figcaption { font-weight: 600; margin-bottom: .35rem; }
details { margin: 1rem 0; } summary { cursor: pointer; color: var(--muted); }
details table { width: auto; min-width: 50%; margin-top: .5rem; }
.command { margin: 1rem 0 0; }
.command span { display: block; font-size: .8rem; color: var(--muted); margin-bottom: .2rem; }
pre.cmd { margin: 0; padding: .6rem .8rem; background: var(--soft); border: 1px solid var(--rule);
  border-radius: 4px; overflow-x: auto; }
pre.cmd code { user-select: all; -webkit-user-select: all; }
footer { margin-top: 3rem; color: var(--muted); font-size: .85rem; }
"""

# after load: how many images there are and how many failed; read by check_page.py
SCRIPT = """
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  var broken = images.filter(function (im) { return !(im.complete && im.naturalWidth > 0); });
  broken.forEach(function (im) { im.classList.add("broken"); });
  var body = document.body;
  body.setAttribute("data-images-total", String(images.length));
  body.setAttribute("data-images-broken", String(broken.length));
  body.setAttribute("data-images-broken-src",
                    broken.map(function (im) { return im.getAttribute("src"); }).join(" "));
  body.setAttribute("data-page-height", String(document.documentElement.scrollHeight));
  body.setAttribute("data-ready", "1");
});
"""


def esc(value):
    return html.escape(str(value), quote=True)


def href(path):
    """An attribute value linking the relative path (percent-encoded, then escaped)."""
    return esc(urllib.parse.quote(path, safe="/"))


def badge(verdict):
    return f'<span class="badge {VERDICTS[verdict]}">{esc(verdict)}</span>'


def cell(value):
    """A table cell: numbers right-aligned with at most 6 significant digits."""
    if isinstance(value, bool) or value is None:
        return f"<td>{esc(json.dumps(value))}</td>"
    if isinstance(value, int):
        return f'<td class="num">{value}</td>'
    if isinstance(value, float):
        return f'<td class="num">{esc(format(value, ".6g"))}</td>'
    return f"<td>{esc(value)}</td>"


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def table(columns, rows, css_class=""):
    """A table; the heading of a column holding only numbers is right-aligned like its cells."""
    numeric = [bool(rows) and all(is_number(row[i]) for row in rows) for i in range(len(columns))]
    head = "".join(f'<th class="num">{esc(c)}</th>' if n else f"<th>{esc(c)}</th>"
                   for c, n in zip(columns, numeric))
    body = "".join("<tr>" + "".join(cell(v) for v in row) + "</tr>\n" for row in rows)
    attr = f' class="{css_class}"' if css_class else ""
    return f"<table{attr}><thead><tr>{head}</tr></thead>\n<tbody>\n{body}</tbody></table>"


def render_header(report):
    provenance = ", ".join(f"{esc(k)} <code>{esc(v)}</code>" for k, v in report["provenance"].items())
    counts = {v: 0 for v in VERDICTS}
    for _, panel in panels(report):
        counts[panel["verdict"]] += 1
    total = sum(counts.values())
    count_text = " ".join(f"{badge(v)} {n}" for v, n in counts.items())
    return f"""<header>
<h1>{esc(report["title"])}</h1>
<dl class="meta">
<dt>Mode</dt><dd><span class="badge mode">{esc(report["mode"])}</span></dd>
<dt>Made by</dt><dd><code>{esc(report["command"])}</code></dd>
<dt>Provenance</dt><dd>{provenance}</dd>
</dl>
<p class="counts">{total} panel{"s" if total != 1 else ""}: {count_text}</p>
</header>"""


def render_summary(report):
    rows = []
    for fig, panel in panels(report):
        rows.append(f"""<tr><td><a href="#{esc(fig["id"])}">{esc(fig["id"])}</a></td>
<td><a href="#{esc(panel["id"])}">{esc(panel["title"])}</a></td>
<td>{esc(panel["paper"])}</td><td>{esc(panel["measured"])}</td><td>{badge(panel["verdict"])}</td></tr>""")
    return f"""<section class="summary">
<h2>Summary</h2>
<table class="summary"><thead><tr><th>Figure</th><th>Panel</th><th>Paper</th><th>Measured</th>
<th>Verdict</th></tr></thead>
<tbody>
{chr(10).join(rows)}
</tbody></table>
</section>"""


def render_media(panel):
    out = []
    if panel["images"]:
        out.append('<div class="images">')
        for path in panel["images"]:
            out.append(f'<figure><a href="{href(path)}" title="open full size">'
                       f'<img src="{href(path)}" alt="{esc(path)}"></a>'
                       f"<figcaption>{esc(path)}</figcaption></figure>")
        out.append("</div>")
    for path in panel.get("videos", []):
        out.append(f'<figure class="videos"><video controls preload="metadata" src="{href(path)}">'
                   f'<a href="{href(path)}">{esc(path)}</a></video>'
                   f'<figcaption><a href="{href(path)}">{esc(path)}</a></figcaption></figure>')
    for t in panel.get("tables", []):
        out.append(f'<figure class="table"><figcaption>{esc(t["caption"])}</figcaption>'
                   f'{table(t["columns"], t["rows"])}</figure>')
    return "\n".join(out)


def render_numbers(numbers):
    if not numbers:
        return ""
    rows = [[key, value if isinstance(value, (int, float, str)) or value is None else json.dumps(value)]
            for key, value in numbers.items()]
    return (f"<details><summary>All numbers ({len(rows)})</summary>"
            f'{table(["name", "value"], rows)}</details>')


def render_panel(panel):
    pid = esc(panel["id"])
    return f"""<article class="panel" id="{pid}">
<h3>{esc(panel["title"])}<a class="anchor" href="#{pid}" title="link to this panel">#</a></h3>
<dl class="claims">
<dt>Paper:</dt><dd>{esc(panel["paper"])}</dd>
<dt>Measured:</dt><dd>{esc(panel["measured"])}</dd>
</dl>
<p class="verdict">{badge(panel["verdict"])} {esc(panel["reason"])}</p>
{render_media(panel)}
{render_numbers(panel["numbers"])}
<div class="command"><span>Remake this panel:</span><pre class="cmd"><code>{esc(panel["command"])}</code></pre></div>
</article>"""


def render(report):
    """The whole page as one string."""
    figures = []
    for fig in report["figures"]:
        body = "\n".join(render_panel(p) for p in fig["panels"])
        figures.append(f'<section class="figure" id="{esc(fig["id"])}">\n'
                       f'<h2>{esc(fig["title"])}</h2>\n{body}\n</section>')
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{esc(report["title"])}</title>
<style>{CSS}</style>
</head>
<body>
<main>
{render_header(report)}
{render_summary(report)}
{chr(10).join(figures)}
<footer>Written by tools/report/page.py from report.json ({esc(report["format"])}).</footer>
</main>
<script>{SCRIPT}</script>
</body>
</html>
"""


def write_atomically(path, text):
    """Writes text to path through a temporary file in the same folder and a rename."""
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix=".index-", suffix=".html.tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def main(argv):
    if len(argv) != 2 or argv[1].startswith("-"):
        print("usage: page.py DIR   (reads DIR/report.json, writes DIR/index.html)", file=sys.stderr)
        return 2
    folder = argv[1]
    if not os.path.isfile(os.path.join(folder, "report.json")):
        print(f"page.py: no report.json in {folder}", file=sys.stderr)
        return 2
    try:
        report = load_report(folder)
    except ReportError as e:
        print(f"page.py: {folder}/report.json is not a valid report, nothing written:\n{e}",
              file=sys.stderr)
        return 1
    out = os.path.join(folder, "index.html")
    write_atomically(out, render(report))
    print(f"page.py: wrote {out} ({len(panels(report))} panels)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
