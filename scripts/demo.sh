#!/usr/bin/env bash
# Installs missing Debian packages, builds mechsim and runs the main demo scenario, then plots it (a PNG
# per port and one page of them all) and writes its 3D replay (one HTML page, open it in a browser).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${MECHSIM_JOBS:-2}
scenario=${1:-$root/scenarios/rus6_tracking.yaml}
# The main demo needs only the CLI, rus6 and the blocks; another scenario may load any plugin.
target=mechsim_runtime
[[ $# -eq 0 ]] && target=mechsim_demo
"$root/scripts/setup-debian.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$root/build" --target "$target" -j"$jobs"  # no tests or benchmarks
mkdir -p "$root/out"
results="$root/out/$(basename "${scenario%.yaml}").csv"
replay="${results%.csv}.html"
"$root/build/bin/mechsim" run "$scenario" -o "$results" --animate "$replay"
plots="${results%.csv}_plots.html"
"$root/build/bin/mechsim" plot "$results" --scenario "$scenario" -o "$root/out" --html "$plots"
echo "demo: results in $results, figures in $root/out (all on one page: $plots), replay in $replay" >&2
