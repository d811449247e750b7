#!/usr/bin/env bash
# The report page tools (tools/report/page.py, check_page.py) on a fixture report built at test
# time by make_fixture.py in a scratch folder. Usage: report_page_test.sh CASE, one of
#   passes         page.py writes index.html and check_page.py accepts it (chromium headless)
#   missing-image  check_page.py fails, naming the image, when a PNG of a panel is deleted
#   blank-image    check_page.py fails when a PNG is replaced by a white one, and when by a
#                  matplotlib figure with empty axes
#   bad-verdict    page.py refuses a report.json with an unknown verdict and writes nothing
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tools="$here/../../tools/report"
python=/usr/bin/python3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$python" "$here/make_fixture.py" "$dir"

# expect_fail WORDS... -- CMD...: CMD exits with status 1 and its stderr holds every word
expect_fail() {
  local words=()
  while [ "$1" != "--" ]; do words+=("$1"); shift; done
  shift
  local status=0
  "$@" > "$dir/out.txt" 2> "$dir/err.txt" || status=$?
  cat "$dir/out.txt" "$dir/err.txt"
  if [ "$status" -ne 1 ]; then
    echo "FAIL: expected exit status 1, got $status: $*"
    exit 1
  fi
  for w in "${words[@]}"; do
    if ! grep -qF -- "$w" "$dir/err.txt"; then
      echo "FAIL: the error message does not mention '$w'"
      exit 1
    fi
  done
}

case "${1:-}" in
  passes)
    "$python" "$tools/page.py" "$dir"
    test -s "$dir/index.html"
    test -z "$(find "$dir" -name '.index-*')"  # no temporary file left behind
    grep -q 'id="fig7-timing"' "$dir/index.html"
    grep -q 'second gap &lt;11 cm&gt; &amp; &quot;quotes&quot;' "$dir/index.html"  # escaped
    if grep -qE '(src|href)="(https?:|//|/)' "$dir/index.html"; then
      echo "FAIL: index.html links outside its folder"
      exit 1
    fi
    "$python" "$tools/check_page.py" "$dir" --screenshot "$dir/shot.png"
    test -s "$dir/shot.png"
    ;;
  missing-image)
    "$python" "$tools/page.py" "$dir"
    rm "$dir/fig7/joints.png"
    expect_fail "fig7/joints.png: missing" "did not load in the browser" "fig7/joints.png" \
      -- "$python" "$tools/check_page.py" "$dir"
    ;;
  blank-image)
    "$python" "$tools/page.py" "$dir"
    cp "$dir/fig9/fig9.png" "$dir/fig9.orig.png"
    "$python" -c 'import sys; from PIL import Image; Image.new("RGB", (640, 480), "white").save(sys.argv[1])' \
      "$dir/fig9/fig9.png"
    expect_fail "fig9/fig9.png: nearly uniform" -- "$python" "$tools/check_page.py" "$dir"
    mv "$dir/fig9.orig.png" "$dir/fig9/fig9.png"
    cp "$dir/empty-axes.png" "$dir/fig7/fig7.png"
    expect_fail "fig7/fig7.png: 1 empty axes" -- "$python" "$tools/check_page.py" "$dir"
    ;;
  bad-verdict)
    "$python" - "$dir/report.json" <<'EOF'
import json, sys
report = json.load(open(sys.argv[1]))
report["figures"][1]["panels"][0]["verdict"] = "sort of"
del report["figures"][0]["panels"][1]["reason"]
json.dump(report, open(sys.argv[1], "w"))
EOF
    expect_fail "figure 'fig9', panel 'fig9-success': field 'verdict' is 'sort of'" \
      "figure 'fig7', panel 'fig7-second-gap': missing field 'reason'" \
      -- "$python" "$tools/page.py" "$dir"
    if [ -n "$(find "$dir" -name 'index.html' -o -name '.index-*')" ]; then
      echo "FAIL: page.py wrote a file although report.json is invalid"
      exit 1
    fi
    ;;
  *)
    echo "usage: $0 passes|missing-image|blank-image|bad-verdict" >&2
    exit 2
    ;;
esac
echo "report page test $1: ok"
