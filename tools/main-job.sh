#!/usr/bin/env bash
# The main job run by tools/setup.sh: the CEC2022 suite self-check against the
# official reference values, then the embedded default study
# (experiments/studies/quickstart.json) with its report: tables, statistics, figures
# in out/quickstart/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
mhbench=build/tools/mhbench
ref="${MHBENCH_SHARED:-$root/../shared}/cec2022/reference_values.json"
if [ -f "$ref" ]; then
  "$mhbench" check cec2022 --reference "$ref"
fi
# the runs, then (the same command) the report, tables, statistics and figures
"$mhbench" run experiments/studies/quickstart.json --out out/quickstart --threads "$(nproc)"
echo "main job: report, tables and figures in out/quickstart/"
