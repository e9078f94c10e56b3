#!/usr/bin/env bash
# The GNU parallel lines of docs/scaling-out.md, run as the doc gives them:
#   tests/scale_out/parallel_line.sh MHBENCH_BINARY
# In a temporary folder laid out as a checkout (build/tools/mhbench, and a
# small study at the path each block's S= names), runs the doc's block for a
# study and its block for a UAV scenario study, and compares each merged
# directory with an unsharded run. Exits 77 (skipped) where GNU parallel or
# jq is missing.
# MHBENCH_PARALLEL_TIME_LIMIT=S (default 100) bounds the whole test; MHBENCH_PARALLEL_KEEP=1
# keeps the temporary folder (logs, outputs) for a look.
set -euo pipefail
# shellcheck source=tests/scale_out/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

binary=${1:?usage: parallel_line.sh MHBENCH_BINARY}
[ -x "$binary" ] || fail "$binary: not an executable (build the mhbench target)"
need parallel jq
parallel --version 2>/dev/null | grep -q '^GNU parallel' || skip "'parallel' is not GNU parallel (Debian: parallel)"
binary=$(cd "$(dirname "$binary")" && pwd)/$(basename "$binary")

deadline=$((SECONDS + ${MHBENCH_PARALLEL_TIME_LIMIT:-100}))  # under ctest's TIMEOUT
tmp=$(mktemp -d /tmp/mhbench-parallel.XXXXXX)
cleanup() {
  local rc=$?
  cd /
  if [ -n "${MHBENCH_PARALLEL_KEEP:-}" ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
  exit "$rc"
}
trap cleanup EXIT
work=$tmp/work
mkdir -p "$work/build/tools"
ln -s "$binary" "$work/build/tools/mhbench"
cd "$work"
# --will-cite: no citation notice; HOME: GNU parallel's own files stay in the temporary folder
run_block() {
  HOME=$tmp PARALLEL=--will-cite limited bash -euo pipefail "$1" >"$1.log" 2>&1 ||
    { cat "$1.log" >&2; fail "the doc's block $(basename "$1" .sh) failed or reached the time limit"; }
}

# a study
doc_block parallel >"$tmp/parallel.sh"
study=$(block_study "$tmp/parallel.sh")
write_study "$study"
run_block "$tmp/parallel.sh"
limited "$binary" run "$study" --threads 2 --no-progress --out whole >/dev/null || fail "the unsharded run failed"
same_results whole "$(block_merged "$tmp/parallel.sh")"
say "the doc's parallel line: the merged report holds the unsharded run's $(wc -l <whole/runs.jsonl) results"

# a UAV scenario study: shards, merge, then the study's own output settings
doc_block parallel-uav >"$tmp/parallel-uav.sh"
study=$(block_study "$tmp/parallel-uav.sh")
write_uav_study "$study"
run_block "$tmp/parallel-uav.sh"
limited "$binary" run "$study" --threads 2 --no-progress --out whole-uav >/dev/null 2>&1 ||
  fail "the unsharded UAV run failed"
same_uav_outputs whole-uav "$(block_merged "$tmp/parallel-uav.sh")"
say "the doc's UAV lines: the merged outputs and figures are the unsharded run's ($(wc -l <whole-uav/flights.jsonl) flights)"
say "passed"
