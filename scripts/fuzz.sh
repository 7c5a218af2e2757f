#!/usr/bin/env bash
# Fuzzes the scenario reader and the modelDescription.xml reader with libFuzzer under AddressSanitizer
# and UndefinedBehaviorSanitizer (clang), each for MECHSIM_FUZZ_SECONDS (default 60), starting from
# the seeds, the kept regression cases and the shipped scenarios (tests/fuzz/README.md). A crash
# fails the script; its input is left in build-fuzz/crashes/ to keep as a regression case.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${MECHSIM_JOBS:-2}
seconds=${MECHSIM_FUZZ_SECONDS:-60}
build="$root/build-fuzz"
fuzz="$root/tests/fuzz"

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DMECHSIM_WERROR=ON -DMECHSIM_SANITIZE=ON -DMECHSIM_FUZZ=ON \
  -DMECHSIM_BUILD_BENCHMARKS=OFF
cmake --build "$build" --target scenario_fuzzer model_description_fuzzer -j"$jobs"

mkdir -p "$build/crashes"
fuzz_one() {  # target, seed folders...
  local target=$1; shift
  local corpus="$build/corpus/$target"
  mkdir -p "$corpus"
  local seeds file
  for seeds in "$@"; do
    for file in "$seeds"/*; do [[ -f $file ]] && cp -f "$file" "$corpus"/; done
  done
  echo "== fuzzing ${target} for ${seconds} s" >&2
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/bin/${target}_fuzzer" "$corpus" -dict="$fuzz/${target}.dict" -max_total_time="$seconds" \
    -max_len=65536 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/crashes/${target}-" -print_final_stats=1
}
fuzz_one scenario "$fuzz/seeds/scenario" "$fuzz/regressions/scenario" "$root/scenarios"
fuzz_one model_description "$fuzz/seeds/model_description" "$fuzz/regressions/model_description" "$root/tests/fmi/lag_gain"
echo "== fuzzing found nothing" >&2
