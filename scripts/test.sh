#!/usr/bin/env bash
# The test suite: the Release build's tests (unit, end-to-end on the real map, the package consumer, the
# report in headless Chromium), then the same tests under AddressSanitizer + UndefinedBehaviorSanitizer.
# Run scripts/setup.sh first on a new machine (scripts/quickstart.sh does).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"

# Sanitizers: the library, the CLI and the tests (the benchmarks are not built). Leaks are not checked here
# (detect_leaks=0): ASan's leak checker needs ptrace, which some sandboxes forbid, and where it cannot run it
# fails every test. Run with detect_leaks=1 by hand where ptrace is allowed.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DARENA_SANITIZE=ON -DARENA_BUILD_BENCHMARKS=OFF
cmake --build build-sanitize -j"$jobs"
ASAN_OPTIONS="abort_on_error=1:detect_leaks=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
  ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -E "^(package_consumer|report_js|report_browser)$"
