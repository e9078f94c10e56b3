#!/usr/bin/env bash
# The GNU parallel lines of docs/scaling-out.md, run as the doc gives them:
#   tests/scale_out/parallel_line.sh MHBENCH_BINARY
# In a temporary folder laid out as a checkout (build/tools/mhbench, and a
# small study at the path the doc's S= names), runs the doc's block, then
# compares its merged report with an unsharded run. Exits 77 (skipped) where
# GNU parallel or jq is missing.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

binary=${1:?usage: parallel_line.sh MHBENCH_BINARY}
[ -x "$binary" ] || fail "$binary: not an executable (build the mhbench target)"
need parallel jq
parallel --version 2>/dev/null | grep -q '^GNU parallel' || skip "'parallel' is not GNU parallel (Debian: parallel)"
binary=$(cd "$(dirname "$binary")" && pwd)/$(basename "$binary")

tmp=$(mktemp -d /tmp/mhbench-parallel.XXXXXX)
trap 'rc=$?; cd /; [ -n "${MHBENCH_KEEP:-}" ] && say "kept $tmp" || rm -rf "$tmp"; exit $rc' EXIT
work=$tmp/work
mkdir -p "$work/build/tools"
ln -s "$binary" "$work/build/tools/mhbench"
doc_block parallel >"$tmp/parallel.sh"
study=$(sed -n 's/^S=\([^ ]*\).*/\1/p' "$tmp/parallel.sh")
[ -n "$study" ] || fail "the parallel block of $doc names no study (a line S=FILE)"
write_study "$work/$study"
cd "$work"
# --will-cite: no citation notice; HOME: GNU parallel's own files stay in the temporary folder
HOME=$tmp PARALLEL=--will-cite bash -euo pipefail "$tmp/parallel.sh" >"$tmp/parallel.log" 2>&1 ||
  { cat "$tmp/parallel.log" >&2; fail "the doc's parallel block failed"; }
"$binary" run "$study" --threads 2 --no-progress --out whole >/dev/null
same_results whole out/study
say "the doc's parallel line: the merged report holds the unsharded run's $(wc -l <whole/runs.jsonl) results"
say "passed"
