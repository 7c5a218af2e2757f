#!/usr/bin/env bash
# Installs the Debian 12 packages mechsim needs, skipping those already present.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libeigen3-dev            # Eigen 3.4
  libsundials-dev          # SUNDIALS 6.4 (IDA + dense linear solver)
  libboost-dev libboost-filesystem-dev   # Boost.DLL (header-only) + Filesystem 1.74
  libyaml-cpp-dev          # scenario files
  libzip-dev libtinyxml2-dev   # FMU archives and modelDescription.xml
  libhdf5-dev              # `mechsim sweep` results
  slurm-wlm munge          # the Slurm test of `mechsim sweep --slurm` (a one-node cluster on localhost)
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox              # `mechsim plot`
  clang libclang-rt-14-dev # libFuzzer and its sanitizer runtimes (scripts/fuzz.sh)
  nodejs npm               # three.js (pinned in package-lock.json) for the `mechsim animate` page
  chromium                 # the replay page's browser test (headless)
)
missing=()
for p in "${packages[@]}"; do
  # NodeSource's nodejs bundles npm and conflicts with Debian's npm package.
  [[ $p == npm ]] && command -v npm >/dev/null && continue
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
