#!/usr/bin/env bash
# Installs this build into a temporary prefix, builds the out-of-tree example
# (docs/examples/out-of-tree-optimizer) against it with find_package(mhbench),
# runs its study (MyOpt beside registered optimizers) and its conformance
# tests on MyOpt, and runs the installed mhbench command.
#   out_of_tree_example.sh BUILD_DIR EXAMPLE_DIR
set -euo pipefail
build=$1
example=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
"$tmp/prefix/bin/mhbench" describe LSHADE >/dev/null
cmake -S "$example" -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/build" -j"$(nproc)" >/dev/null
"$tmp/build/myopt_study" "$example/study.json" "$tmp/out"
python3 - "$tmp/out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
algos = {x["algorithm"] for x in r["results"]}
assert algos == {"MyOpt", "LSHADE", "RandomSearch"}, algos
runs = sum(len(x["runs"]) for x in r["results"])
assert runs == 3 * 2 * 3, runs
print(f"out-of-tree study: {sorted(algos)}, {runs} runs")
PY
test -s "$tmp/out/tables/mean_D5.md" || { ls -R "$tmp/out"; echo "no tables written" >&2; exit 1; }
ctest --test-dir "$tmp/build" -R MyOpt --output-on-failure | tail -3
# Its own test ran, and the conformance tests ran on it.
n=$(ctest --test-dir "$tmp/build" -N -R MyOpt | grep -c "Test #") || true
[ "$n" -ge 8 ] || { echo "expected the conformance tests on MyOpt, found $n" >&2; exit 1; }
