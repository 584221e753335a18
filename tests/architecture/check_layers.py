#!/usr/bin/env python3
"""Fails on an include that goes up the layers (issue #13): every project #include "..." in
the sources is resolved to the file it names, and the folder holding that file must be one the
including folder may use (ALLOWED, the README's architecture diagram). Prints each violation as
file:line: and exits 1; with --edges, prints the folder-to-folder edges found.

  check_layers.py SOURCE_DIR [--edges]
  check_layers.py --readme README.md   (the drawing in its "## Architecture" block is ALLOWED)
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
    "recorder": ["dds", "mcap"],
    "agents/firmware": ["geom", "util"],
    "agents/models": ["util"],
    "agents": ["agents/firmware", "agents/models"],
    "world": ["geom", "util"],
    "mission": ["geom"],
    "planner": ["geom"],
    "mission_server/mapping": ["geom"],
    "mission_server/render": ["geom", "util"],
    "mission_server/web": ["mission"],
    "sim": ["agents", "world", "mission", "dds", "missionlog"],
    "experiments": ["agents", "world", "sim"],
    "mission_server": ["mission", "dds", "missionlog", "recorder", "planner", "mission_server/mapping",
                       "mission_server/render", "mission_server/web", "world"],
    "cli": ["sim", "mission_server", "experiments"],
}
# tests/ and bench/ may include anything; generated IDL headers belong to idl.
INCLUDE_DIRS = ["", "planner/include", "mission_server/mapping/include",
                "mission_server/render/include", "mission_server/web/include",
                "mission_server/foxglove/include"]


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
    if re.match(r"(swarm_(agent|mission|sim)|rmw_dds_common)\.h$", os.path.basename(name)):
        return "idl/" + os.path.basename(name)  # idlc's output (build/idl/generated)
    return None


def readme_edges(path):
    """The direct edges drawn in README.md's Architecture block: each line holds chains
    "a ──> b, c ──> d" (several per line, apart by 2+ spaces); "x, y: nothing ..." lists
    folders with no edges; "m/{a,b}" is m/a, m/b; "(note)" is ignored."""
    text = open(path, encoding="utf-8").read()
    block = text.split("## Architecture", 1)[1].split("```", 2)[1]
    edges, nodes = set(), set()

    def names(part):
        out = []
        part = re.sub(r"\([^)]*\)", "", part)
        for name in re.findall(r"[\w/]+\{[^}]*\}|[\w/]+", part):
            m = re.match(r"([\w/]+)\{([^}]*)\}", name)
            out += [m.group(1) + x.strip() for x in m.group(2).split(",")] if m else [name]
        return out

    for line in block.strip().splitlines():
        if ":" in line:
            nodes.update(names(line.split(":", 1)[0]))
            continue
        for seg in re.split(r"\s{2,}", line.strip()):
            parts = [names(p) for p in seg.split("──>")]
            for lo, hi in zip(parts, parts[1:]):
                edges.update((a, b) for a in lo for b in hi)
            for p in parts:
                nodes.update(p)
    return edges, nodes


def check_readme(path):
    drawn, nodes = readme_edges(path)
    checked = {(a, b) for a, ds in ALLOWED.items() for b in ds}
    bad = [f"{path}: draws {a} ──> {b}, which check_layers.py does not allow" for a, b in sorted(drawn - checked)]
    bad += [f"{path}: does not draw {a} ──> {b}, which check_layers.py allows" for a, b in sorted(checked - drawn)]
    bad += [f"{path}: does not name the layer {n}" for n in sorted(set(ALLOWED) - nodes)]
    bad += [f"{path}: names {n}, which check_layers.py does not know" for n in sorted(nodes - set(ALLOWED))]
    for b in bad:
        print(b)
    if bad:
        return 1
    print(f"check_layers: the README draws the checked graph ({len(checked)} edges)")
    return 0


def main():
    if sys.argv[1] == "--readme":
        return check_readme(sys.argv[2])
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
