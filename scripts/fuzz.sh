#!/usr/bin/env bash
# Coverage-guided fuzzing of arena's readers (docs/fuzzing.md): builds the libFuzzer harnesses of fuzz/ in
# build-fuzz (clang, -DARENA_FUZZ=ON: ASan + UBSan) and runs each named harness (default: all) for SECONDS
# (default 600), one after the other, with the limits of the campaign: -timeout=1 (an input over 1 s is a
# finding), -rss_limit_mb=2048 and -malloc_limit_mb=2048. Each harness grows its corpus in
# build-fuzz/corpus/<name> (kept between runs), seeded from fuzz/corpus/<name>, with its dictionary
# fuzz/<name>.dict when there is one; findings go to build-fuzz/findings/<name>/ and the log to
# build-fuzz/logs/<name>.log. Prints per harness the executions, the coverage (cov: edges, ft: features) and
# the findings; exits 1 if there is one.
#   scripts/fuzz.sh [SECONDS] [HARNESS...]      e.g. scripts/fuzz.sh 60 scenario result
# Environment: ARENA_FUZZ_BUILD (build folder, default build-fuzz), CXX (default clang++-14, else clang++),
# ARENA_FUZZ_FLAGS (more libFuzzer flags: e.g. "-fork=1 -ignore_timeouts=1 -ignore_crashes=1 -ignore_ooms=1" runs
# each input batch in a child process and goes on past findings, collecting them all; -detect_leaks=0).
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=600
if [ $# -gt 0 ] && [[ "$1" =~ ^[0-9]+$ ]]; then
  seconds="$1"
  shift
fi
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then
  for source in fuzz/fuzz_*.cpp; do
    name="$(basename "$source" .cpp)"
    harnesses+=("${name#fuzz_}")
  done
fi
for name in "${harnesses[@]}"; do
  [ -f "fuzz/fuzz_$name.cpp" ] || { echo "fuzz.sh: no harness fuzz/fuzz_$name.cpp" >&2; exit 2; }
done

build="${ARENA_FUZZ_BUILD:-build-fuzz}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cxx="${CXX:-$(command -v clang++-14 || command -v clang++ || true)}"
  [ -n "$cxx" ] || { echo "fuzz.sh: clang++ not found (Debian: apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" -DARENA_FUZZ=ON \
    -DARENA_BUILD_TESTS=OFF -DARENA_BUILD_BENCHMARKS=OFF -DARENA_BUILD_APPS=OFF
fi
targets=()
for name in "${harnesses[@]}"; do targets+=("fuzz_$name"); done
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"

mkdir -p "$build/logs"
summary="$(printf '%-16s %8s %12s %8s %8s %8s %9s\n' harness seconds executions cov ft corpus findings)"
failed=0
for name in "${harnesses[@]}"; do
  corpus="$build/corpus/$name"
  findings="$build/findings/$name"
  log="$build/logs/$name.log"
  mkdir -p "$corpus" "$findings"
  dictionary=()
  [ -f "fuzz/$name.dict" ] && dictionary=("-dict=fuzz/$name.dict")
  echo "fuzz.sh: $name for $seconds s (log $log)" >&2
  marker="$build/logs/.$name.start"
  touch "$marker"  # the findings of this run are the files newer than it
  status=0
  # shellcheck disable=SC2086  # ARENA_FUZZ_FLAGS is a list of flags
  "$build/fuzz/fuzz_$name" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -print_final_stats=1 "${dictionary[@]}" -artifact_prefix="$findings/" ${ARENA_FUZZ_FLAGS:-} \
    "$corpus" "fuzz/corpus/$name" >"$log" 2>&1 || status=$?
  done_line="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  # -fork=1 prints no final stats: its status lines count the executions of every job.
  [ -n "$executions" ] || executions="$(sed -n 's/^#\([0-9]*\).*/\1/p' <<<"$done_line")"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done_line")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done_line")"
  units="$(find "$corpus" -type f | wc -l)"
  found="$(find "$findings" -type f -newer "$marker" \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)"
  if [ "$status" -ne 0 ] && [ "$found" -eq 0 ]; then found="exit $status"; fi
  [ "$found" = "0" ] || failed=1
  summary+="$(printf '\n%-16s %8s %12s %8s %8s %8s %9s' "$name" "$seconds" "${executions:-?}" "${cov:-?}" "${ft:-?}" \
    "$units" "$found")"
done
echo "$summary"
if [ "$failed" -ne 0 ]; then
  echo "fuzz.sh: findings (inputs in $build/findings/<harness>/, logs in $build/logs/)" >&2
  exit 1
fi
