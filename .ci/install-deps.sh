#!/usr/bin/env bash
# Installs the Debian 12 packages that building, testing and reporting need.
# Used by ./test.sh, ./reproduce.sh and .ci/run. Safe to run again.
set -euo pipefail
packages=(
  cmake ninja-build g++ clang libclang-rt-14-dev ccache
  libboost-dev libboost-graph-dev libeigen3-dev libyaml-cpp-dev
  catch2 libcli11-dev libspdlog-dev libfmt-dev nlohmann-json3-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy python3-yaml python3-pytest graphviz
  slurm-wlm
  pybind11-dev python3-dev python3-nbclient python3-ipykernel python3-nbformat
  python3-venv python3-pip python3-setuptools python3-wheel
  chromium nodejs
)
# The live page's browser test (tests/live) needs npm too; a nodejs that brings its own
# (NodeSource's) must not be replaced by Debian's npm package.
command -v npm >/dev/null 2>&1 || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "installing: ${missing[*]}"
$sudo env DEBIAN_FRONTEND=noninteractive apt-get update -qq
$sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
