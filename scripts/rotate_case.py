#!/usr/bin/env python3
"""Rotates a case (scene.json + constraints.json) about the floor centre by
an integer number of degrees, clockwise seen from above (bearings grow by
DEG): walls, openings, items, per-mode poses, `point:[x, z]` selectors and a
given floor polygon. A rectangle becomes a room with no wall along an axis:
the probe for angled walls (docs/benchmarks.md "Rotated rooms").

  scripts/rotate_case.py CASE_DIR DEG OUT_DIR
"""
import json, math, os, re, sys


def rotate_xz(x, z, deg):
    # A bearing f points along (sin f, -cos f); adding deg to every bearing
    # is this rotation of positions.
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return x * c - z * s, x * s + z * c


def rotate_location(loc, deg):
    x, z = rotate_xz(loc[0], loc[2], deg)
    return [round(x, 6), loc[1], round(z, 6)]


def rotate_facing(f, deg):
    return (int(f) + deg) % 360


def rotate_entry(e, deg):
    if "location" in e and isinstance(e["location"], list) and len(e["location"]) == 3:
        e["location"] = rotate_location(e["location"], deg)
    if "facing" in e and isinstance(e["facing"], (int, float)):
        e["facing"] = rotate_facing(e["facing"], deg)
    for pose in (e.get("poses") or {}).values():
        rotate_entry(pose, deg)


def rotate_selectors(node, deg):
    pattern = re.compile(r"^point:\[\s*([-0-9.eE+]+)\s*,\s*([-0-9.eE+]+)\s*\]$")
    if isinstance(node, dict):
        return {k: rotate_selectors(v, deg) for k, v in node.items()}
    if isinstance(node, list):
        return [rotate_selectors(v, deg) for v in node]
    if isinstance(node, str):
        m = pattern.match(node)
        if m:
            x, z = rotate_xz(float(m.group(1)), float(m.group(2)), deg)
            return f"point:[{x:.6f}, {z:.6f}]"
    return node


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    case, deg, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    scene = json.load(open(os.path.join(case, "scene.json")))
    for e in scene.get("room_structure", []):
        poly = e.get("polygon")
        if isinstance(poly, list):
            e["polygon"] = [list(map(lambda v: round(v, 6), rotate_xz(p[0], p[1], deg))) for p in poly]
        rotate_entry(e, deg)
    for e in scene.get("furniture", []):
        rotate_entry(e, deg)
    for z in scene.get("zones", []) or []:  # solver-recorded rectangles: centre [x, z]
        if isinstance(z.get("center"), list) and len(z["center"]) == 2:
            z["center"] = [round(v, 6) for v in rotate_xz(z["center"][0], z["center"][1], deg)]
        rotate_entry(z, deg)
    os.makedirs(out, exist_ok=True)
    json.dump(scene, open(os.path.join(out, "scene.json"), "w"), indent=1)
    constraints = rotate_selectors(json.load(open(os.path.join(case, "constraints.json"))), deg)
    json.dump(constraints, open(os.path.join(out, "constraints.json"), "w"), indent=1)


if __name__ == "__main__":
    main()
