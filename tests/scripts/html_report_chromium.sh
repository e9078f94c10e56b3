#!/usr/bin/env bash
# report.html in a real browser: a small study's report rendered by headless
# Chromium to a PNG, which must not be blank, with the study's title in the
# page and no request for anything outside the file. Skipped (77) without
# Chromium.
#   html_report_chromium.sh MHBENCH
set -euo pipefail
mhbench=$1
chromium=$(command -v chromium || command -v chromium-browser || true)
[ -n "$chromium" ] || { echo "SKIP: chromium is not installed (tools/setup.sh installs the Debian package chromium)"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$mhbench" run --algorithms RandomSearch,LSHADE --problems basic:sphere,basic:rastrigin --dims 5 --runs 3 \
  --max-fes 2000 --population 20 --seed 3 --name html-check --out "$tmp/study" --no-progress >/dev/null
test -s "$tmp/study/report.html"
if grep -Eq '(src|href)="(https?:)?//' "$tmp/study/report.html"; then
  echo "FAIL: report.html refers to something outside the file" >&2; exit 1
fi
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$tmp/profile")
timeout 60 "$chromium" "${flags[@]}" --window-size=1200,1600 --screenshot="$tmp/page.png" \
  "file://$tmp/study/report.html" >/dev/null 2>&1 || true
test -s "$tmp/page.png" || { echo "FAIL: Chromium wrote no screenshot" >&2; exit 1; }
timeout 60 "$chromium" "${flags[@]}" --dump-dom "file://$tmp/study/report.html" 2>/dev/null > "$tmp/dom.html" || true
grep -q "<title>mhbench: html-check</title>" "$tmp/dom.html" || { echo "FAIL: the rendered page has not the study's title" >&2; exit 1; }
grep -q "<svg" "$tmp/dom.html" || { echo "FAIL: no inline figure in the rendered page" >&2; exit 1; }
python3 - "$tmp/page.png" <<'PY'
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
pos, idat, width, height = 8, b"", 0, 0
while pos < len(data):
    n, kind = struct.unpack(">I4s", data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b"IHDR":
        width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
    elif kind == b"IDAT":
        idat += body
    pos += 12 + n
raw = zlib.decompress(idat)
# Distinct bytes over the image (filter bytes included): a blank page has a handful.
distinct = len(set(raw))
dark = sum(1 for b in raw[::7] if b < 128)
print(f"screenshot {width}x{height}, {distinct} distinct byte values, {dark} dark samples")
assert width == 1200 and height == 1600, "unexpected size"
assert distinct > 20 and dark > 1000, "the page looks blank"
PY
# A UAV study's page: its outcome tables and its maps, inline.
"$mhbench" run "$(dirname "$0")/../../experiments/studies/uav_smoke.json" --out "$tmp/uav" --threads 2 >/dev/null 2>&1
test -s "$tmp/uav/report.html" || { echo "FAIL: the UAV study wrote no report.html" >&2; exit 1; }
if grep -Eq '(src|href)="(https?:)?//' "$tmp/uav/report.html"; then
  echo "FAIL: the UAV report.html refers to something outside the file" >&2; exit 1
fi
timeout 60 "$chromium" "${flags[@]}" --dump-dom "file://$tmp/uav/report.html" 2>/dev/null > "$tmp/uav_dom.html" || true
grep -q "<title>mhbench: uav_smoke</title>" "$tmp/uav_dom.html" || { echo "FAIL: the UAV page has not the study's title" >&2; exit 1; }
grep -q "<th>COLLISION_TERRAIN</th>" "$tmp/uav_dom.html" || { echo "FAIL: no outcome table in the UAV page" >&2; exit 1; }
grep -q "<figcaption>mean_paths</figcaption>" "$tmp/uav_dom.html" || { echo "FAIL: no map in the UAV page" >&2; exit 1; }
echo "report.html rendered by $("$chromium" --version 2>/dev/null | head -1)"
