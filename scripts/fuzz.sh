#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (address and undefined-behaviour sanitizers,
# asserts on) in build-fuzz/ and runs each for SECONDS on a scratch copy of its seed corpus
# fuzz/corpus/<name>/ (the repository's corpus is never written). Non-zero if any target finds a
# crash, a hang (one input over 10 s), an out-of-memory or a leak; the input that did it is kept in
# build-fuzz/artifacts/<name>/ and the log's tail is printed.
#   usage: scripts/fuzz.sh SECONDS [NAME ...]   (NAME: config, param, model_file, legacy_model_file,
#          record)
# Environment: JOBS (build jobs, default 2), BUILD_FUZZ (build folder, default build-fuzz),
# FUZZ_SEED (libFuzzer's -seed; default 0, a new random seed each run; CI uses 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:?usage: scripts/fuzz.sh SECONDS [NAME ...]}
shift
case $seconds in '' | *[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$seconds'" >&2; exit 2 ;; esac
build=${BUILD_FUZZ:-$root/build-fuzz}
jobs=${JOBS:-2}
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/fuzz/*_fuzz.cc; do names+=("$(basename "$f" _fuzz.cc)"); done
fi
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (Debian: clang, libclang-rt-14-dev)" >&2; exit 2; }

# asserts stay on (no -DNDEBUG): a broken invariant is a finding too
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DSARNWALK_FUZZ=ON -DSARNWALK_WERROR=OFF >/dev/null
targets=()
for n in "${names[@]}"; do targets+=("${n}_fuzz"); done
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
failed=()
for n in "${names[@]}"; do
  [ -d "$root/fuzz/corpus/$n" ] || { echo "fuzz.sh: no seed corpus fuzz/corpus/$n" >&2; exit 2; }
  mkdir -p "$scratch/$n/corpus" "$build/artifacts/$n"
  cp -r "$root/fuzz/corpus/$n/." "$scratch/$n/corpus/"
  log="$build/artifacts/$n/fuzz.log"
  echo "== ${n}_fuzz: ${seconds} s, $(ls "$scratch/$n/corpus" | wc -l) seeds"
  if (cd "$scratch/$n" && "$build/${n}_fuzz" -max_total_time="$seconds" -rss_limit_mb=2048 \
        -timeout=10 -seed="${FUZZ_SEED:-0}" -print_final_stats=1 -artifact_prefix="$build/artifacts/$n/" corpus) \
        >"$log" 2>&1; then
    grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb)|^#[0-9]+ *DONE' "$log" | tr '\n' ' '
    echo "corpus $(ls "$scratch/$n/corpus" | wc -l) inputs; ok"
  else
    echo "!! ${n}_fuzz failed; log $log, input:" $(ls "$build/artifacts/$n" | grep -v fuzz.log)
    tail -n 40 "$log"
    failed+=("$n")
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: ${#names[@]} targets, ${seconds} s each, nothing found"
