#!/usr/bin/env bash
# Installs the official CEC2022 data files where mhbench looks by default:
# $MHBENCH_CEC2022_DATA if set, else ${XDG_DATA_HOME:-~/.local/share}/mhbench/cec2022.
# Copies ${MHBENCH_SHARED:-../shared}/cec2022/input_data when present, otherwise downloads the
# official package (CEC2022.zip of P-N-Suganthan/2022-SO-BO) and extracts
# CEC2022/C-Code/input_data. The data is never put inside the repository.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
dest=${MHBENCH_CEC2022_DATA:-${XDG_DATA_HOME:-$HOME/.local/share}/mhbench/cec2022}

if [ -f "$dest/shift_data_12.txt" ] && [ -f "$dest/M_12_D20.txt" ]; then
  echo "cec2022 data: already installed in $dest"
  exit 0
fi
mkdir -p "$dest"
shared="${MHBENCH_SHARED:-$root/../shared}/cec2022/input_data"
if [ -d "$shared" ]; then
  cp "$shared"/*.txt "$dest"/
  echo "cec2022 data: copied from $shared to $dest"
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
url="https://github.com/P-N-Suganthan/2022-SO-BO/raw/main/CEC2022.zip"
echo "cec2022 data: downloading $url"
curl -fL --retry 3 -o "$tmp/CEC2022.zip" "$url"
unzip -q "$tmp/CEC2022.zip" -d "$tmp/x"
src=$(find "$tmp/x" -type d -path '*C-Code/input_data' | head -n 1)
[ -n "$src" ] || { echo "cec2022 data: C-Code/input_data not found in the package" >&2; exit 1; }
cp "$src"/*.txt "$dest"/
echo "cec2022 data: installed in $dest"
