#!/usr/bin/env bash
# Builds (if needed) and runs every test through ctest.
#   tools/test.sh              Release build in build/
#   tools/test.sh --sanitize   AddressSanitizer + UBSan build in build-sanitize/
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
export CCACHE_BASEDIR="$root"  # ccache (when installed) then shares objects between checkouts
bash tools/install-cec2022-data.sh >/dev/null
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  # -O1 with line tables: readable sanitizer stacks at half the compile time of -O2 -g.
  # The prefix map writes paths relative to the checkout into the debug info, so
  # ccache (with CCACHE_BASEDIR) shares these objects between checkouts too.
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_CXX_FLAGS_SANITIZE="-O1 -g1 -fdebug-prefix-map=$root=." \
    -DMHBENCH_SANITIZE=ON -DMHBENCH_BUILD_BENCHMARKS=OFF -DMHBENCH_PYTHON=OFF >/dev/null
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  dir=build
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
cmake --build "$dir" -j"$(nproc)"
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)"
