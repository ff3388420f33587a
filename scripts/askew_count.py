#!/usr/bin/env python3
"""Counts items (every item with a numeric facing: floor, wall and on:
items) whose facing is more than 2 degrees off every quarter turn
of every wall's bearing in solved scenes: the "askew" column of
docs/benchmarks.md. Scenes are the solved.json files under the given folders
(what scripts/sweep.py writes) or scene files named directly. A room with
no walls listed is measured against the compass axes.

  scripts/askew_count.py DIR_OR_SCENE...
"""
import glob, json, os, sys


def main():
    scenes = []
    for p in sys.argv[1:]:
        scenes += sorted(glob.glob(os.path.join(p, "**", "solved.json"), recursive=True)) if os.path.isdir(p) else [p]
    total = askew = 0
    for f in scenes:
        scene = json.load(open(f))
        items = scene.get("furniture", [])
        axes = [e["facing"] for e in scene.get("room_structure", [])
                if e.get("type", e.get("name", "")).startswith("wall") and isinstance(e.get("facing"), (int, float))] or [0]
        n = k = 0
        for it in items:
            facing = it.get("facing")
            if not isinstance(facing, (int, float)):
                continue
            n += 1
            off = min(min(r, 90 - r) for r in ((facing - a) % 90 for a in axes))
            if off > 2:
                k += 1
        print(f"{os.path.relpath(f):60s} askew {k:2d} / {n:2d}")
        total += n
        askew += k
    print(f"askew {askew} / {total}")


if __name__ == "__main__":
    main()
