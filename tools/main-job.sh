#!/usr/bin/env bash
# The main job run by tools/setup.sh: the CEC2022 suite self-check against the
# official reference values.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
ref="${MHBENCH_SHARED:-$root/../shared}/cec2022/reference_values.json"
if [ -f "$ref" ]; then
  build/tools/mhbench check cec2022 --reference "$ref"
else
  build/tools/mhbench check cec2022
fi
