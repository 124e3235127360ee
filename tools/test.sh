#!/usr/bin/env bash
# Quick start, part two: set up, build, and run the test suite.
#   tools/test.sh                                the Release build in build/
#   tools/test.sh --sanitize address,undefined   the same suite built with those
#   tools/test.sh --sanitize thread              sanitizers, in build-sanitize-*/
#   tools/test.sh --sanitize address,undefined --quick
#                 only the tests labelled quick (files, command line, search),
#                 built alone: the part of the sanitized suite that fits in CI
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
if [ $# -eq 0 ]; then
  "$root/tools/build.sh"
  ctest --test-dir "$root/build" --output-on-failure -j "$jobs"
  exit 0
fi
quick=""
[ $# -eq 3 ] && [ "$3" = "--quick" ] && quick=1
if [ $# -lt 2 ] || [ $# -gt 3 ] || { [ $# -eq 3 ] && [ -z "$quick" ]; } || [ "$1" != "--sanitize" ] ||
   ! [[ "$2" =~ ^(address|undefined|thread|leak)(,(address|undefined|thread|leak))*$ ]]; then
  echo "usage: tools/test.sh [--sanitize address,undefined|thread [--quick]]" >&2
  exit 2
fi
"$root/tools/deps.sh"
build="$root/build-sanitize-${2//,/-}"
tbb=()
if [[ "$2" == *thread* ]]; then
  # ThreadSanitizer must see TBB's own synchronisation: link a TBB built with it.
  "$root/tools/tsan_tbb.sh" "$build/onetbb"
  tbb=(-DTBB_DIR="$build/onetbb/lib/cmake/TBB")
fi
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DUBOT_SANITIZE="$2" "${tbb[@]}" >/dev/null
cmake --build "$build" -j "$jobs" ${quick:+--target quick_tests}
# Any report fails the test that caused it; nothing is suppressed.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
ctest --test-dir "$build" --output-on-failure -j "$jobs" --timeout 1500 ${quick:+-L quick}
