#!/usr/bin/env python3
"""Fails on an include that goes up the layers (issue #13): every project #include "..." in
the sources is resolved to the file it names, and the folder holding that file must be one the
including folder may use (ALLOWED, the README's architecture diagram). Prints each violation as
file:line: and exits 1; with --edges, prints the folder-to-folder edges found.

  check_layers.py SOURCE_DIR [--edges]
"""
import os
import re
import sys

# Each library folder and the folders it may include from (transitively closed below).
# Lowest first; the README's "Architecture" section draws the same graph.
ALLOWED = {
    "geom": [],
    "util": [],
    "mcap": [],
    "idl": [],
    "dds": ["idl", "util"],
    "missionlog": ["dds"],
    "agents/firmware": ["geom", "util"],
    "agents/models": ["agents/firmware"],
    "agents": ["agents/firmware", "agents/models"],
    "world": ["geom", "agents/models"],
    "mission": ["geom"],
    "planner": [],
    "mission_server/mapping": ["geom"],
    "mission_server/render": ["geom", "util"],
    "mission_server/web": ["mission"],
    "sim": ["agents", "world", "mission", "dds", "missionlog"],
    "agents/experiments": ["agents", "world", "sim"],
    "mission_server": ["mission", "dds", "missionlog", "planner", "mission_server/mapping",
                       "mission_server/render", "mission_server/web", "world"],
    "cli": ["sim", "mission_server", "agents/experiments"],
}
# tests/ and bench/ may include anything; generated IDL headers belong to idl.
INCLUDE_DIRS = ["", "planner/include", "mission_server/mapping/include",
                "mission_server/render/include", "mission_server/web/include"]


def closure(node, seen=None):
    seen = set() if seen is None else seen
    for d in ALLOWED.get(node, []):
        if d not in seen:
            seen.add(d)
            closure(d, seen)
    return seen


def node_of(rel):
    best = None
    for n in ALLOWED:
        if rel == n or rel.startswith(n + "/"):
            if best is None or len(n) > len(best):
                best = n
    return best


def resolve(root, rel_dir, name):
    for base in [rel_dir] + INCLUDE_DIRS:
        cand = os.path.normpath(os.path.join(base, name))
        if os.path.isfile(os.path.join(root, cand)):
            return cand
    if re.match(r"swarm_(agent|mission|sim)\.h$", os.path.basename(name)):
        return "idl/" + os.path.basename(name)  # idlc's output (build/idl/generated)
    return None


def main():
    root = os.path.abspath(sys.argv[1])
    edges, bad = set(), []
    for dirpath, dirnames, files in os.walk(root):
        dirnames[:] = [d for d in dirnames if not d.startswith((".", "build")) and d != "node_modules"]
        rel_dir = os.path.relpath(dirpath, root)
        src = node_of(rel_dir)
        if src is None:
            continue  # tests/, bench/, docs/ ...
        allowed = closure(src) | {src}
        for f in files:
            if not f.endswith((".h", ".hpp", ".cpp", ".c")):
                continue
            path = os.path.join(dirpath, f)
            for lineno, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m:
                    continue
                target = resolve(root, rel_dir, m.group(1))
                if target is None:
                    bad.append(f"{os.path.relpath(path, root)}:{lineno}: cannot resolve \"{m.group(1)}\"")
                    continue
                dst = node_of(os.path.dirname(target))
                if dst is None or dst == src:
                    continue
                edges.add((src, dst))
                if dst not in allowed:
                    bad.append(f"{os.path.relpath(path, root)}:{lineno}: {src} includes "
                               f"{target} ({dst}): not a layer below {src}")
    if "--edges" in sys.argv:
        for s, d in sorted(edges):
            print(f"{s} -> {d}")
    for b in bad:
        print(b)
    if bad:
        print(f"check_layers: {len(bad)} include(s) against the layers", file=sys.stderr)
        return 1
    print(f"check_layers: ok, {len(edges)} folder edges, all downward")
    return 0


if __name__ == "__main__":
    sys.exit(main())
