# shellcheck shell=bash
# Sourced by the scale-out tests (slurm_array.sh, parallel_line.sh): the
# commands they run are the blocks of docs/scaling-out.md, read from the doc
# itself, so the doc's recipes cannot rot unnoticed.
#
# A block is the fenced block that follows a line `<!-- scale-out: NAME -->`.

skip_code=77  # ctest SKIP_RETURN_CODE

say() { echo "scale-out: [${SECONDS}s] $*" >&2; }
skip() { say "SKIPPED: $*"; exit "$skip_code"; }
fail() { say "FAILED: $*"; exit 1; }

doc=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/docs/scaling-out.md

# doc_block NAME: print the block NAME of the doc, or fail.
doc_block() {
  local text
  text=$(awk -v want="<!-- scale-out: $1 -->" '
    $0 == want { armed = 1; next }
    armed && /^```/ { if (inside) exit; inside = 1; next }
    inside { print }' "$doc")
  [ -n "$text" ] || fail "no block '$1' in $doc (a line '<!-- scale-out: $1 -->' before a fenced block)"
  printf '%s\n' "$text"
}

# limited COMMAND...: COMMAND (and its children) stopped at $deadline (SECONDS),
# which each test sets under ctest's TIMEOUT so that its own clean-up runs.
limited() {
  # shellcheck disable=SC2154  # deadline: set by the test that sources this file
  ((SECONDS < deadline)) || fail "time limit reached before: $*"
  timeout $((deadline - SECONDS)) "$@"
}

# need CMD...: skip unless every command is installed.
need() {
  local missing=()
  for c in "$@"; do command -v "$c" >/dev/null 2>&1 || missing+=("$c"); done
  ((${#missing[@]} == 0)) || skip "not installed: ${missing[*]} (tools/setup.sh installs them)"
}

# write_study FILE: a study of seconds whose 48 tasks split unevenly over
# shards (two algorithms, three functions, two dimensions, four runs).
write_study() {
  mkdir -p "$(dirname "$1")"
  cat >"$1" <<'EOF'
{
  "name": "scale-out-test",
  "algorithms": [{"name": "RandomSearch", "label": "RS"}, "LSHADE"],
  "problems": [{"suite": "basic", "functions": "all", "dims": [2, 5]}],
  "runs": 4, "max_fes": 3000, "population": 20, "seed": 19
}
EOF
}

# block_study FILE: the study file a block names (its line S=FILE), or fail.
block_study() {
  local s
  s=$(sed -n 's/^S=\([^ ]*\).*/\1/p' "$1")
  [ -n "$s" ] || fail "$(basename "$1") of $doc names no study (a line S=FILE)"
  printf '%s\n' "$s"
}

# block_merged FILE: the directory the block's `mhbench merge` writes, or fail.
block_merged() {
  local d
  d=$(sed -n 's/.*mhbench merge .* --out \([^ ]*\).*/\1/p' "$1" | head -n 1)
  [ -n "$d" ] || fail "$(basename "$1") of $doc has no 'mhbench merge ... --out DIR'"
  printf '%s\n' "$d"
}

# write_uav_study FILE: a UAV scenario study of seconds: 4 flights (one test
# UAV per mission of scenario 1), one algorithm, every trajectory drawn.
write_uav_study() {
  mkdir -p "$(dirname "$1")"
  cat >"$1" <<'EOF'
{"kind": "uav-scenario", "name": "scale-out-uav", "scenario": "scenario1", "algorithms": ["EO"],
 "uavs_per_mission": 1, "trajectories": "all"}
EOF
}

# same_uav_outputs A B: UAV output directories A and B hold the same flights
# (in any order, timing aside) and byte-identical outputs and figures.
same_uav_outputs() {
  local f norm='del(.wall_seconds)'
  [ "$(wc -l <"$1/flights.jsonl")" -gt 0 ] || fail "$1/flights.jsonl is empty"
  cmp -s <(jq -cS "$norm" "$1/flights.jsonl" | sort) <(jq -cS "$norm" "$2/flights.jsonl" | sort) ||
    fail "$1 and $2 hold different flights"
  for f in "$1"/*; do
    case ${f##*/} in flights.jsonl | timing.json) continue ;; esac
    diff -r "$f" "$2/${f##*/}" >/dev/null || fail "$f and $2/${f##*/} differ"
  done
  [ -n "$(ls "$1/figures")" ] || fail "$1/figures is empty"
}

# same_results A B: the report.json of directories A and B hold the same
# results, environment and timing aside (as tests/test_runner.cpp compares),
# the same tables, and the same statistics (but for the path of their source).
same_results() {
  local norm='del(.environment) | .results[].runs[] |= del(.wall_seconds)'
  [ -f "$1/report.json" ] || fail "no $1/report.json"
  [ -f "$2/report.json" ] || fail "no $2/report.json"
  [ "$(jq '.results | length' "$1/report.json")" -gt 0 ] || fail "$1/report.json has no results"
  if ! cmp -s <(jq -S "$norm" "$1/report.json") <(jq -S "$norm" "$2/report.json"); then
    diff <(jq -S "$norm" "$1/report.json") <(jq -S "$norm" "$2/report.json") | head -20 >&2
    fail "$1 and $2 hold different results"
  fi
  diff -r "$1/tables" "$2/tables" >&2 || fail "$1/tables and $2/tables differ"
  cmp -s <(jq -S 'del(.source)' "$1/statistics.json") <(jq -S 'del(.source)' "$2/statistics.json") ||
    fail "$1/statistics.json and $2/statistics.json differ"
}
