#!/usr/bin/env bash
# Builds mechsim and runs the whole test suite twice: a Release build with warnings as errors, then
# an AddressSanitizer + UndefinedBehaviorSanitizer build; then a ThreadSanitizer build of the host
# and its multi-threaded tests; then fuzzes the readers of scenario files and modelDescription.xml for
# a minute each. Installs missing Debian packages first.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${MECHSIM_JOBS:-2}
"$root/scripts/setup-debian.sh"

echo "== Release build (-Werror) and tests" >&2
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DMECHSIM_WERROR=ON
cmake --build "$root/build" -j"$jobs"
ctest --test-dir "$root/build" -j"$jobs" --output-on-failure --timeout 900

echo "== ASan + UBSan build and tests" >&2
# -O1 -g1: what the sanitizers' documentation recommends (usable speed, file:line in reports), and
# it compiles much faster than -O2 -g. Long simulations run shortened there (tests/support horizon.hpp).
cmake -S "$root" -B "$root/build-sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMECHSIM_WERROR=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DMECHSIM_SANITIZE=ON -DMECHSIM_BUILD_BENCHMARKS=OFF
cmake --build "$root/build-sanitize" -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-sanitize" -j"$jobs" --output-on-failure --timeout 1800
echo "== ThreadSanitizer build of the host and its multi-threaded tests" >&2
# The master, its step pool and thread choice, the CLI, and whole scenarios on two threads (two rus6
# loops). Not the plugin-probe tests whose fixtures crash on purpose: ThreadSanitizer reports the
# crash itself instead of letting the child die of the signal the tests expect.
cmake -S "$root" -B "$root/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMECHSIM_WERROR=ON \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DMECHSIM_TSAN=ON -DMECHSIM_BUILD_BENCHMARKS=OFF
cmake --build "$root/build-tsan" --target host_tests rus6_scenario_tests -j"$jobs"
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --test-dir "$root/build-tsan" -j"$jobs" --output-on-failure --timeout 1800 \
  -R "^(BlocksDemo|Cli|CsvWriter|Island|Master|Plot|Plugin|Scenario|StepPool|ThreadChoice|TwoRus6Loops|Rus6Scenario)" \
  -E "CrashOrHang|SurvivesPluginsThatCrash"
echo "== libFuzzer runs of the scenario and modelDescription.xml readers (ASan + UBSan)" >&2
"$root/scripts/fuzz.sh"
echo "== all tests passed" >&2
