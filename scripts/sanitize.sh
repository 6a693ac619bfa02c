#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer (GCC) in build-asan/ and
# runs the whole test suite on it: any heap error, undefined behaviour or leak in campelo's code
# fails the test that hit it. Leaks inside third-party libraries, seen on valid input, are
# suppressed in fuzz/lsan.supp (each with its reason).
# Usage: scripts/sanitize.sh [CTEST_ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAMPELO_SANITIZE=ON >/dev/null
if ! cmake --build "$build" --parallel "$(nproc)" >"$build/build.log" 2>&1; then
  grep -E "error|FAILED" "$build/build.log" | head -40
  echo "sanitize: the build failed (whole log: $build/build.log)"
  exit 1
fi
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=0
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Sanitized code runs 2-4 times slower: the tests get a longer limit.
ctest --test-dir "$build" --output-on-failure --timeout 1500 --parallel "$(nproc)" "$@"
