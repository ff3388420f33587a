#!/usr/bin/env python3
"""Counts items (every item with a numeric facing: floor, wall and on:
items) whose facing is more than 2 degrees off every quarter turn
(facing mod 90) in solved scenes: the "askew" column of
docs/benchmarks.md. Scenes are the solved.json files under the given folders
(what scripts/sweep.py writes) or scene files named directly. Rooms whose
walls are not on the compass axes would need each wall's direction; the
bundled and generated rooms all are.

  scripts/askew_count.py DIR_OR_SCENE...
"""
import glob, json, os, sys


def main():
    scenes = []
    for p in sys.argv[1:]:
        scenes += sorted(glob.glob(os.path.join(p, "**", "solved.json"), recursive=True)) if os.path.isdir(p) else [p]
    total = askew = 0
    for f in scenes:
        items = json.load(open(f)).get("furniture", [])
        n = k = 0
        for it in items:
            facing = it.get("facing")
            if not isinstance(facing, (int, float)):
                continue
            n += 1
            r = facing % 90
            if min(r, 90 - r) > 2:
                k += 1
        print(f"{os.path.relpath(f):60s} askew {k:2d} / {n:2d}")
        total += n
        askew += k
    print(f"askew {askew} / {total}")


if __name__ == "__main__":
    main()
