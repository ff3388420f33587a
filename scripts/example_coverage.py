#!/usr/bin/env python3
"""Coverage of the example suite (examples/<case>/): prints a table of the cases and
checks the suite's requirements (issue 5, "Example suite"). Exits 1 when one is not met.

    scripts/example_coverage.py [--examples DIR] [--f2s BUILD/cli/f2s] [--markdown]

Standard library only. The reference case (spare_room, the paper's appendix case) is
listed but not counted toward the requirements. With --f2s every case is also run
through `f2s validate` (must exit 0) and `f2s check` (must exit 0 or 1, never 2).
With --markdown the case table is printed as Markdown (for examples/README.md).
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys

# The paper's appendix case, kept as the parser's one-shot example: its brief has no
# metadata line, so its room type and persona are given here.
REFERENCE = {"spare_room": ("spare room", "one adult who works there, hosts movie nights and overnight guests")}

CRITERIA = ["S1", "S2", "S3", "S4", "S5", "E1", "E2", "E3", "E4",
            "A1", "A2", "A3", "A4", "N1", "N2", "N3", "N4"]
# The numeric kinds of the constraint spec (size_ratio and body_fit are check-only).
NUMERIC_KINDS = ["inside_room", "no_overlap", "supported", "against_wall", "wall_mount_solid",
                 "door_swing_clear", "door_approach_clear", "threshold_clear", "window_clear",
                 "use_face_open", "path_clearance", "sightline", "clearance_zone", "near", "facing",
                 "aligned", "cluster_coherent", "size_ratio", "visual_balance", "reach", "body_fit",
                 "viewing", "zone_free", "zone_separation", "workflow", "daylight", "glare",
                 "acoustic_separation", "heat_clearance"]
JUDGED_KINDS = ["llm_check", "vlm_check"]
ROOM_TYPES = ["bedroom", "kitchen", "living room", "dining room", "studio/atelier", "home library",
              "guest room", "nursery", "great room", "mezzanine"]
# Personas like the paper's: a keyword that must appear in some case's persona line.
PERSONAS = {"a retired couple": "retired couple", "a chef": "chef", "a performer who dresses at home": "performer",
            "a child with autism": "autism", "a video creator": "video creator", "a wheelchair user": "wheelchair",
            "a family with a toddler": "toddler", "someone who entertains often": "entertain"}
MIN_CASES = 12
MIN_CASES_PER_CRITERION = 3
MIN_CASES_PER_KIND = 2
MIN_L_SHAPES = 2
MIN_MODE_CASES = 3
BRIEF_WORDS = (150, 300)
ITEMS = (8, 25)
PERSONA_REF = re.compile(r"^persona:([A-Za-z0-9_\-]+|\*)\.[a-z_]+(\.min|\.max)?$")


# --- room geometry: the walls' inner faces chained end to start (as dsl/room.cc) ---

def wall_kind(e):
    if "type" in e:
        return e["type"]
    for k in ("wall", "floor", "ceiling", "door", "window", "opening", "vent", "radiator"):
        if e.get("name", "").startswith(k):
            return k
    return "?"


def inner_face(w):
    f = math.radians(w["facing"])
    n = (math.sin(f), -math.cos(f))         # inward normal (bearing direction)
    phi = math.radians(180 - w["facing"])   # yaw about +Y
    u = (math.cos(phi), -math.sin(phi))     # wall local +X: to the right of a person inside facing it
    t = w["dimensions"][2]
    c = (w["location"][0] + 0.5 * t * n[0], w["location"][2] + 0.5 * t * n[1])
    L = w["dimensions"][0]
    return (c[0] - 0.5 * L * u[0], c[1] - 0.5 * L * u[1]), (c[0] + 0.5 * L * u[0], c[1] + 0.5 * L * u[1])


def floor_polygon(scene):
    rs = scene["room_structure"]
    for e in rs:
        if wall_kind(e) == "floor" and "polygon" in e:
            return [tuple(p) for p in e["polygon"]]
    walls = [inner_face(e) for e in rs if wall_kind(e) == "wall"]
    if len(walls) < 3:
        return []
    order, used = [walls[0]], {0}
    while len(order) < len(walls):
        end = order[-1][1]
        j = min((k for k in range(len(walls)) if k not in used),
                key=lambda k: math.hypot(walls[k][0][0] - end[0], walls[k][0][1] - end[1]))
        used.add(j)
        order.append(walls[j])
    pts = []
    for k in range(len(order)):
        (a0, a1), (b0, b1) = order[k], order[(k + 1) % len(order)]
        da = (a1[0] - a0[0], a1[1] - a0[1])
        db = (b1[0] - b0[0], b1[1] - b0[1])
        den = da[0] * db[1] - da[1] * db[0]
        if abs(den) < 1e-12:
            pts.append(((a1[0] + b0[0]) / 2, (a1[1] + b0[1]) / 2))
            continue
        t = ((b0[0] - a0[0]) * db[1] - (b0[1] - a0[1]) * db[0]) / den
        pts.append((a0[0] + t * da[0], a0[1] + t * da[1]))
    return pts


def reflex_count(pts):
    n = len(pts)
    area2 = sum(pts[i][0] * pts[(i + 1) % n][1] - pts[(i + 1) % n][0] * pts[i][1] for i in range(n))
    sign = 1 if area2 > 0 else -1
    count = 0
    for i in range(n):
        p, q, r = pts[i - 1], pts[i], pts[(i + 1) % n]
        cross = (q[0] - p[0]) * (r[1] - q[1]) - (q[1] - p[1]) * (r[0] - q[0])
        if cross * sign < -1e-9:
            count += 1
    return count


def polygon_area(pts):
    n = len(pts)
    return abs(sum(pts[i][0] * pts[(i + 1) % n][1] - pts[(i + 1) % n][0] * pts[i][1] for i in range(n))) / 2


# --- one case ---------------------------------------------------------------

def read_brief(path):
    text = open(path, encoding="utf-8").read()
    lines = text.splitlines()
    room_type = persona = ""
    body = []
    for line in lines:
        m = re.match(r"^Room type:\s*(.+?)\.\s*Persona:\s*(.+)$", line.strip())
        if m:
            room_type, persona = m.group(1).strip().lower(), m.group(2).strip()
            continue
        if line.startswith("#"):
            continue
        body.append(line)
    words = len(" ".join(body).split())
    return room_type, persona, words


def persona_refs(obj, out):
    if isinstance(obj, dict):
        for v in obj.values():
            persona_refs(v, out)
    elif isinstance(obj, list):
        for v in obj:
            persona_refs(v, out)
    elif isinstance(obj, str) and obj.startswith("persona:"):
        out.append(obj)


def analyse(case_dir):
    name = os.path.basename(case_dir.rstrip("/"))
    problems = []
    scene = json.load(open(os.path.join(case_dir, "scene.json"), encoding="utf-8"))
    cons = json.load(open(os.path.join(case_dir, "constraints.json"), encoding="utf-8"))
    room_type, persona, words = read_brief(os.path.join(case_dir, "brief.md"))
    if not room_type and name in REFERENCE:
        room_type, persona = REFERENCE[name]
    if not room_type:
        problems.append("brief.md has no 'Room type: ... Persona: ...' line")
    if not BRIEF_WORDS[0] <= words <= BRIEF_WORDS[1]:
        problems.append("brief.md has %d words (want %d-%d)" % (words, *BRIEF_WORDS))

    rs = scene["room_structure"]
    walls = [e for e in rs if wall_kind(e) == "wall"]
    doors = [e for e in rs if wall_kind(e) == "door"]
    openings = [e for e in rs if wall_kind(e) == "opening"]
    windows = [e for e in rs if wall_kind(e) == "window"]
    heat = [e for e in rs if wall_kind(e) in ("radiator", "vent")]
    items = scene["furniture"]
    if any(not (w["dimensions"][2] > 0) for w in walls):
        problems.append("a wall has no thickness")
    if not any("swing" in d and "hinge" in d for d in doors):
        problems.append("no door with swing and hinge")
    if not any(e.get("main") for e in doors + openings):
        problems.append("no main door")
    if not windows:
        problems.append("no window entry")
    for w in windows:
        sill = w["location"][1] - w["dimensions"][1] / 2
        if sill <= 0.05:
            problems.append("window %s has no sill" % w["name"])
    if not ITEMS[0] <= len(items) <= ITEMS[1]:
        problems.append("%d items (want %d-%d)" % (len(items), *ITEMS))
    pts = floor_polygon(scene)
    l_shape = len(walls) == 6 and len(pts) == 6 and reflex_count(pts) == 1

    constraints = cons.get("constraints", [])
    kinds = {c["kind"] for c in constraints}
    criteria = {c["criterion"] for c in constraints}
    for c in constraints:
        if not c.get("rule") or not c.get("if_fail"):
            problems.append("constraint %s lacks rule or if_fail" % c.get("id"))
    if not kinds & set(JUDGED_KINDS):
        problems.append("no llm_check or vlm_check")
    refs = []
    persona_refs(constraints, refs)
    bad = [r for r in refs if not PERSONA_REF.match(r)]
    if bad:
        problems.append("malformed persona references: %s" % ", ".join(sorted(set(bad))))
    if not any(r.startswith("persona:*.") for r in refs):
        problems.append('no "persona:*.<param>" threshold')
    if not any(not r.startswith("persona:*.") for r in refs):
        problems.append('no "persona:<id>.<param>" threshold')
    personas = cons.get("personas", [])
    if not personas:
        problems.append("no personas")
    for p in personas:
        if "body" not in p or "mobility" not in p:
            problems.append("persona %s lacks body or mobility" % p.get("id"))
    for key in ("activities", "clusters", "zones"):
        if not cons.get(key):
            problems.append("no %s" % key)
    modes = cons.get("modes", [])
    with_states = any(m.get("states") for m in modes)
    with_moves = any(m.get("moves") for m in modes)
    mode_text = ", ".join(
        m["id"] + ("[" + "; ".join(["%s=%s" % kv for kv in m.get("states", {}).items()] +
                                   (["moves " + "+".join(m["moves"])] if m.get("moves") else [])) + "]"
                   if m.get("states") or m.get("moves") else "")
        for m in modes)
    return {
        "name": name, "room_type": room_type, "persona": persona, "words": words,
        "items": len(items), "constraints": len(constraints),
        "numeric": sum(1 for c in constraints if c["kind"] not in JUDGED_KINDS),
        "judged": sum(1 for c in constraints if c["kind"] in JUDGED_KINDS),
        "criteria": criteria, "kinds": kinds, "modes": mode_text, "states_and_moves": with_states and with_moves,
        "l_shape": l_shape, "walls": len(walls), "area": polygon_area(pts) if pts else 0.0,
        "doors": len(doors), "openings": len(openings), "windows": len(windows), "heat": len(heat),
        "mobility": sorted({p.get("mobility", "none") for p in personas}),
        "problems": problems, "dir": case_dir,
    }


def run_f2s(binary, case):
    scene = os.path.join(case["dir"], "scene.json")
    cons = os.path.join(case["dir"], "constraints.json")
    out = []
    v = subprocess.run([binary, "validate", scene, cons], capture_output=True, text=True)
    if v.returncode != 0:
        out.append("f2s validate exit %d: %s" % (v.returncode, (v.stderr or v.stdout).strip()[:300]))
    c = subprocess.run([binary, "check", scene, cons], capture_output=True, text=True)
    if c.returncode not in (0, 1):
        out.append("f2s check exit %d: %s" % (c.returncode, (c.stderr or c.stdout).strip()[:300]))
    case["check_exit"] = c.returncode
    return out


# --- the suite --------------------------------------------------------------

def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", default=os.path.join(here, "..", "examples"))
    ap.add_argument("--f2s", help="path to the f2s binary: also run validate and check on every case")
    ap.add_argument("--markdown", action="store_true", help="print the case table as Markdown")
    args = ap.parse_args()

    dirs = sorted(d for d in os.listdir(args.examples)
                  if os.path.isfile(os.path.join(args.examples, d, "constraints.json")))
    cases = [analyse(os.path.join(args.examples, d)) for d in dirs]
    failures = []
    for c in cases:
        if args.f2s:
            c["problems"] += run_f2s(args.f2s, c)
        failures += ["%s: %s" % (c["name"], p) for p in c["problems"]]
    counted = [c for c in cases if c["name"] not in REFERENCE]

    if args.markdown:
        print("| case | room type | persona | items | constraints (numeric + judged) | criteria | modes | L-shape |")
        print("|---|---|---|---|---|---|---|---|")
        for c in cases:
            crit = "all 17" if len(c["criteria"]) == 17 else "%d: all but %s" % (
                len(c["criteria"]), ", ".join(x for x in CRITERIA if x not in c["criteria"]))
            print("| [%s](%s/) | %s | %s | %d | %d (%d + %d) | %s | %s | %s |" % (
                c["name"], c["name"], c["room_type"], c["persona"].rstrip("."), c["items"], c["constraints"],
                c["numeric"], c["judged"], crit, c["modes"] or "—", "yes" if c["l_shape"] else "—"))
        return 0 if not failures else 1

    print("cases")
    print("  %-24s %-15s %5s %5s %4s %5s %-7s %-5s %s" % ("case", "room type", "items", "cons", "crit", "m2", "L-shape", "modes", "persona"))
    for c in cases:
        ref = " (reference, not counted)" if c["name"] in REFERENCE else ""
        print("  %-24s %-15s %5d %5d %4d %5.1f %-7s %-5s %s%s" % (
            c["name"], c["room_type"][:15], c["items"], c["constraints"], len(c["criteria"]), c["area"],
            "yes" if c["l_shape"] else "-", "yes" if c["states_and_moves"] else ("some" if c["modes"] else "-"),
            c["persona"][:60], ref))

    print("\ncriteria: cases using each (need >= %d)" % MIN_CASES_PER_CRITERION)
    for k in CRITERIA:
        n = [c["name"] for c in counted if k in c["criteria"]]
        flag = "" if len(n) >= MIN_CASES_PER_CRITERION else "   <-- too few"
        print("  %-3s %2d%s" % (k, len(n), flag))
        if len(n) < MIN_CASES_PER_CRITERION:
            failures.append("criterion %s appears in %d cases" % (k, len(n)))
    print("\nnumeric kinds: cases using each (need >= %d)" % MIN_CASES_PER_KIND)
    for k in NUMERIC_KINDS:
        n = [c["name"] for c in counted if k in c["kinds"]]
        flag = "" if len(n) >= MIN_CASES_PER_KIND else "   <-- too few"
        print("  %-20s %2d%s" % (k, len(n), flag))
        if len(n) < MIN_CASES_PER_KIND:
            failures.append("kind %s appears in %d cases" % (k, len(n)))

    print("\nsuite")
    if len(counted) < MIN_CASES:
        failures.append("%d cases besides the reference (need %d)" % (len(counted), MIN_CASES))
    print("  cases besides the reference: %d (need %d)" % (len(counted), MIN_CASES))
    types = {c["room_type"] for c in counted}
    missing = [t for t in ROOM_TYPES if t not in types]
    print("  room types: %d of %d%s" % (len(ROOM_TYPES) - len(missing), len(ROOM_TYPES),
                                        "; missing " + ", ".join(missing) if missing else ""))
    failures += ["room type %s has no case" % t for t in missing]
    persona_text = " ".join(c["persona"].lower() for c in counted)
    missing = [p for p, kw in PERSONAS.items() if kw not in persona_text]
    print("  personas like the paper's: %d of %d%s" % (len(PERSONAS) - len(missing), len(PERSONAS),
                                                       "; missing " + ", ".join(missing) if missing else ""))
    failures += ["no case for %s" % p for p in missing]
    wheel = [c["name"] for c in counted if "wheelchair" in c["persona"].lower()]
    if wheel and not any("wheelchair" in c["mobility"] for c in counted if c["name"] in wheel):
        failures.append("the wheelchair user's case has no persona with mobility wheelchair")
    print("  wheelchair persona with mobility wheelchair: %s" % ", ".join(
        c["name"] for c in counted if "wheelchair" in c["mobility"]) or "none")
    ls = [c["name"] for c in counted if c["l_shape"]]
    print("  L-shaped rooms (6 walls, one reflex corner): %d (%s)" % (len(ls), ", ".join(ls)))
    if len(ls) < MIN_L_SHAPES:
        failures.append("%d L-shaped rooms (need %d)" % (len(ls), MIN_L_SHAPES))
    ms = [c["name"] for c in counted if c["states_and_moves"]]
    print("  cases with modes using item states and mode moves: %d (%s)" % (len(ms), ", ".join(ms)))
    if len(ms) < MIN_MODE_CASES:
        failures.append("%d cases with states and moves (need %d)" % (len(ms), MIN_MODE_CASES))
    if args.f2s:
        print("  f2s check exit codes: %s" % ", ".join("%s=%s" % (c["name"], c.get("check_exit")) for c in cases))

    if failures:
        print("\nFAILED: %d requirement(s) not met" % len(failures))
        for f in failures:
            print("  " + f)
        return 1
    print("\nOK: every requirement met")
    return 0


if __name__ == "__main__":
    sys.exit(main())
