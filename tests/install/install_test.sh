#!/usr/bin/env bash
# `cmake --install` gives a sarnwalk that works from any folder: installs the build folder $1 into a
# scratch prefix, then, from another scratch folder, lists the courses and runs a short trial
# (robot model and plot scripts from PREFIX/share/sarnwalk, libmujoco through the RPATH).
set -euo pipefail
build=$1
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
test -x "$prefix/bin/sarnwalk"
test -f "$prefix/share/sarnwalk/models/amos2.xml"
test -f "$prefix/share/sarnwalk/tools/plot_experiment.py"
for tool in plots page check_page; do test -f "$prefix/share/sarnwalk/tools/report/$tool.py"; done
cd "$work"
"$prefix/bin/sarnwalk" --version
"$prefix/bin/sarnwalk" courses > /dev/null
"$prefix/bin/sarnwalk" run flat --duration 0.5 --format text | grep -q '^status *ok$'
test -z "$(ls -A "$work")"  # a run without --out writes nothing here
echo "install test: ok"
