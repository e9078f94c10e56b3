#!/usr/bin/env python3
"""Every #include "ROOM/..." of the library's sources must follow an arrow of
CMake: a room may include only the rooms its target links (directly or
through them), as declared by mh_room() and target_link_libraries() in each
folder's CMakeLists.txt (docs/architecture.md). Prints each violation with
file and line; exit 1 if there is one.
    check_arrows.py SOURCE_DIR"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
rooms = {}  # target -> folder (relative)
links = {}  # target -> set of targets
for cm in root.glob("**/CMakeLists.txt"):
    if any(p in ("build", ".git") or p.startswith("build") for p in cm.relative_to(root).parts):
        continue
    text = cm.read_text()
    for name in re.findall(r"mh_room\((\w+)\)", text):
        rooms[name] = cm.parent.relative_to(root).as_posix()
        links.setdefault(name, set())
    for name, args in re.findall(r"target_link_libraries\((\w+)\s+PUBLIC\s+([^)]*)\)", text):
        if name in rooms:
            links[name] |= {a for a in args.split() if a.startswith("mh_")}
if len(rooms) < 5:
    sys.exit(f"check_arrows: found only {len(rooms)} rooms under {root}: is this the source tree?")

def reach(t, seen=None):
    seen = set() if seen is None else seen
    if t not in seen:
        seen.add(t)
        for u in links.get(t, ()):
            reach(u, seen)
    return seen

folder_of = {f: t for t, f in rooms.items()}
def room_of(rel):
    best = None
    for f in folder_of:
        if rel == f or rel.startswith(f + "/"):
            if best is None or len(f) > len(best):
                best = f
    return folder_of.get(best)

bad = []
checked = 0
for path in sorted(root.glob("**/*.[ch]pp")):
    rel = path.relative_to(root).as_posix()
    src = room_of(rel)
    if src is None:
        continue
    allowed = reach(src)
    for no, line in enumerate(path.read_text().splitlines(), 1):
        m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
        if not m:
            continue
        checked += 1
        inc = m.group(1)
        dst = room_of(inc.rsplit("/", 1)[0]) if "/" in inc else src
        if inc.startswith("tools/") or inc.startswith("tests/"):
            bad.append(f"{rel}:{no}: includes {inc}: the library never uses tools/ or tests/")
        elif dst is not None and dst not in allowed:
            bad.append(f"{rel}:{no}: includes {inc}: {rooms[src]} ({src}) has no arrow to {rooms[dst]} ({dst})")
for b in bad:
    print(b)
print(f"check_arrows: {len(rooms)} rooms, {checked} includes, {len(bad)} against an arrow")
sys.exit(1 if bad else 0)
