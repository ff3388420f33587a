#!/usr/bin/env python3
"""Layout metrics (f2s metrics) over solved scenes: collisions, out-of-bounds,
blocked door swings, navigability and front accessibility, per scene and in
sum. Scenes are the solved.json files under the given folders (what
scripts/sweep.py writes) or scene files named directly.

  scripts/metrics_summary.py [--f2s build/cli/f2s] [--agent-width 0.5] DIR_OR_SCENE...
"""
import argparse, glob, json, os, subprocess, sys, tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--f2s", default="build/cli/f2s")
    ap.add_argument("--agent-width", default="0.5")
    ap.add_argument("--name", default="solved.json", help="file to read in each folder")
    ap.add_argument("paths", nargs="+")
    a = ap.parse_args()
    scenes = []
    for p in a.paths:
        if os.path.isdir(p):
            scenes += sorted(glob.glob(os.path.join(p, "**", a.name), recursive=True))
        else:
            scenes.append(p)
    tot = {"scenes": 0, "collisions": 0, "out_of_bounds": 0, "door_swings_blocked": 0, "accessible": 0, "access": 0,
           "navigability": 0.0, "collision_free": 0}
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m.json")
        for s in scenes:
            p = subprocess.run([a.f2s, "metrics", s, "--no-widths", "--agent-width", a.agent_width, "--json", out],
                               capture_output=True, text=True)
            if p.returncode not in (0, 1):
                print(f"{s}: exit {p.returncode}: {p.stderr.strip()[:200]}", file=sys.stderr)
                continue
            m = json.load(open(out))
            label = os.path.relpath(os.path.dirname(s)) if os.path.basename(s) == a.name else s
            print(f"{label:40s} collisions {len(m['collisions']):2d}  oob {len(m['out_of_bounds']):2d}  "
                  f"door {len(m['door_swings_blocked']):2d}  navigability {m['navigability']:.3f}  "
                  f"access {m['accessible']:2d}/{len(m['access']):2d}")
            tot["scenes"] += 1
            tot["collisions"] += len(m["collisions"])
            tot["collision_free"] += not m["collisions"]
            tot["out_of_bounds"] += len(m["out_of_bounds"])
            tot["door_swings_blocked"] += len(m["door_swings_blocked"])
            tot["accessible"] += m["accessible"]
            tot["access"] += len(m["access"])
            tot["navigability"] += m["navigability"]
    n = max(1, tot["scenes"])
    print(f"\n{tot['scenes']} scenes at agent width {a.agent_width} m: collisions {tot['collisions']} "
          f"({tot['collision_free']} scenes collision-free), out of bounds {tot['out_of_bounds']}, "
          f"door swings blocked {tot['door_swings_blocked']}, mean navigability {tot['navigability'] / n:.3f}, "
          f"accessible {tot['accessible']}/{tot['access']} ({100.0 * tot['accessible'] / max(1, tot['access']):.1f}%)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
