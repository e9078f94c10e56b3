#!/usr/bin/env bash
# One-step set-up on Debian 12: installs the missing Debian packages and the
# official CEC2022 data, builds mhbench in Release, then runs the main job.
#   tools/setup.sh [--no-run]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(build-essential cmake git ca-certificates curl unzip ccache
          libeigen3-dev libfmt-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
          libcli11-dev libboost-math-dev gnuplot-nox
          slurm-wlm munge parallel jq)  # the last four: the scale-out tests (tests/scale_out/)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

bash tools/install-cec2022-data.sh

export CCACHE_BASEDIR="$root"  # ccache (when installed) then shares objects between checkouts
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"

if [ "${1:-}" != "--no-run" ]; then
  bash tools/main-job.sh
fi
