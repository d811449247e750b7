#!/usr/bin/env bash
# `sarnwalk reproduce` end to end, on a few figures in quick mode. Usage:
#   reproduce_test.sh SARNWALK CASE, one of
#     page       the report of figs. 5 and 7 is written, and its page loads in chromium headless
#                with every figure (tools/report/check_page.py: no broken or empty image)
#     jobs       the same report.json, byte for byte, with 1 and with 2 worker threads (fig. 3
#                trains its study points in parallel)
#     bad-input  an unknown figure or a bad --jobs exits with status 2, names the value and the
#                valid ones, and writes nothing
set -euo pipefail
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
python=/usr/bin/python3
tools="$(cd "$(dirname "$0")/../.." && pwd)/tools/report"

case "${2:-}" in
  page)
    "$bin" reproduce --quick --only fig5,fig7 --out "$dir/r" > "$dir/out.txt"
    grep -q "report: .*/r/index.html" "$dir/out.txt"
    "$python" "$tools/check_page.py" "$dir/r" --screenshot "$dir/shot.png"
    "$python" - "$dir/r/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
ids = [f["id"] for f in r["figures"]]
assert ids == ["fig5", "fig7"], ids
for f in r["figures"]:
    for p in f["panels"]:
        assert p["verdict"] in ("reproduced", "partly", "not reproduced"), p
        assert p["reason"] and p["measured"] and p["paper"], p["id"]
        assert p["command"] == "sarnwalk reproduce --only %s --quick" % f["id"], p["command"]
PY
    ;;
  jobs)
    "$bin" reproduce --quick --no-page --only fig3,fig5 --jobs 1 --out "$dir/a" > /dev/null
    "$bin" reproduce --quick --no-page --only fig3,fig5 --jobs 2 --out "$dir/b" > /dev/null
    cmp "$dir/a/report.json" "$dir/b/report.json"
    cmp "$dir/a/fig3/g_sweep.csv" "$dir/b/fig3/g_sweep.csv"
    ;;
  bad-input)
    for args in "--only fig10" "--only fig3,nope" "--jobs -3"; do
      status=0
      # shellcheck disable=SC2086
      "$bin" reproduce $args --out "$dir/bad" > "$dir/out.txt" 2> "$dir/err.txt" || status=$?
      cat "$dir/err.txt"
      [ "$status" -eq 2 ] || { echo "FAIL: $args: exit status $status, expected 2"; exit 1; }
      [ ! -e "$dir/bad" ] || { echo "FAIL: $args: wrote $dir/bad"; exit 1; }
    done
    "$bin" reproduce --only fig10 --out "$dir/bad" > "$dir/err.txt" 2>&1 || true
    grep -q "unknown figure 'fig10'; valid: fig3, fig4" "$dir/err.txt"
    "$bin" reproduce --jobs -3 --out "$dir/bad" > "$dir/err.txt" 2>&1 || true
    grep -q "jobs must be in \[0, 1024\].*got -3" "$dir/err.txt"
    ;;
  *)
    echo "usage: reproduce_test.sh SARNWALK page|jobs|bad-input" >&2
    exit 2
    ;;
esac
