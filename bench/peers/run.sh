#!/usr/bin/env bash
# Times ReservoirPy 0.4.2's online RLS loop against sarnwalk's on the same task (N = 30 and 100
# units, 1 input, 3 outputs, 22,500 steps) and prints both and the ratio. Usage:
#   bash bench/peers/run.sh [build-dir]      (default build; configured if it has no cache)
# Installs bench/peers/requirements.txt into .venv/ at the repository root when needed.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-build}"
case "$build" in /*) ;; *) build="$root/$build" ;; esac
steps=22500

venv="$root/.venv"
if [ ! -x "$venv/bin/python" ]; then
  if ! /usr/bin/python3 -m venv "$venv" 2>/dev/null; then
    echo "python3 -m venv failed: installing python3-venv" >&2
    apt-get install -y python3-venv >&2
    /usr/bin/python3 -m venv "$venv"
  fi
fi
if ! "$venv/bin/python" -c 'import reservoirpy, sys; sys.exit(reservoirpy.__version__ != "0.4.2")' 2>/dev/null; then
  "$venv/bin/pip" install --quiet -r "$here/requirements.txt"
fi

if [ ! -f "$build/CMakeCache.txt" ]; then cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null; fi
cmake --build "$build" -j2 --target sarnwalk_rls_loop >/dev/null

field() { "$venv/bin/python" -c 'import json, sys; print(json.loads(sys.argv[1])[sys.argv[2]])' "$1" "$2"; }

printf '%-6s %16s %16s %16s %10s %10s\n' N reservoirpy_s sarnwalk_s sarnwalk_sse2_s ratio ratio_sse2
for units in 30 100; do
  py="$("$venv/bin/python" "$here/reservoirpy_rls.py" --units "$units" --steps "$steps")"
  cc="$("$build/sarnwalk_rls_loop" "$units" "$steps" 5)"
  base="$("$build/sarnwalk_rls_loop" "$units" "$steps" 5 baseline)"
  echo "# $py" >&2
  echo "# $cc" >&2
  echo "# $base" >&2
  t_py="$(field "$py" seconds)"; t_cc="$(field "$cc" seconds)"; t_base="$(field "$base" seconds)"
  "$venv/bin/python" -c 'import sys
n, p, c, b = sys.argv[1], *map(float, sys.argv[2:])
print(f"{n:<6} {p:16.4f} {c:16.4f} {b:16.4f} {p / c:9.1f}x {p / b:9.1f}x")' "$units" "$t_py" "$t_cc" "$t_base"
done
