#!/usr/bin/env bash
# Builds everything with AddressSanitizer and UndefinedBehaviorSanitizer (GCC) in build-asan/ and
# runs the whole test suite on it: any heap error, undefined behaviour or leak in campelo's code
# fails the test that hit it. Leaks inside third-party libraries, seen on valid input, are
# suppressed in fuzz/lsan.supp (each with its reason).
# The Python module is left out: an instrumented module cannot load into an uninstrumented
# interpreter (its own tests run in the normal build).
# Usage: scripts/sanitize.sh [--unit] [CTEST_ARGS...]
#   --unit: only the in-process GoogleTest suite and the library example (`ctest -L unit`), the
#   part .ci/run can afford (about a third of the full run's time).
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-asan
targets=()
labels=()
if [[ ${1:-} == --unit ]]; then
  shift
  targets=(--target campelo_tests api_example)
  labels=(-L unit)
fi
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAMPELO_SANITIZE=ON \
  -DCAMPELO_PYTHON=OFF >/dev/null
if ! cmake --build "$build" --parallel "$(nproc)" "${targets[@]}" >"$build/build.log" 2>&1; then
  grep -E "error|FAILED" "$build/build.log" | head -40
  echo "sanitize: the build failed (whole log: $build/build.log)"
  exit 1
fi
# intercept_tls_get_addr=0: up to GCC 13, the runtime's __tls_get_addr interceptor takes a dynamic
# TLS block whose address is 16 bytes past a page boundary for a glibc 2.19 block and reads a
# bogus range from the two words before it. malloc puts a block there by chance, so the leak
# check's tracer crashed at exit ("Tracer caught signal 11", DTLS in its log), after a test had
# passed, in some memory layouts (google/sanitizers#1322). Without the interceptor the dynamic TLS
# of dlopen'ed libraries is not scanned.
export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=0:intercept_tls_get_addr=0
export LSAN_OPTIONS=suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Sanitized code runs 2-4 times slower: the tests get a longer limit.
ctest --test-dir "$build" --output-on-failure --timeout 1500 --parallel "$(nproc)" "${labels[@]}" "$@"
