#!/usr/bin/env python3
"""Solves generated rooms the solver has never seen and summarizes the exact
results: how often every Tier 1 constraint passes, pass counts per tier
before and after, and wall time. A proxy for unseen rooms (docs/benchmarks.md).

  scripts/sweep.py [--f2s build/cli/f2s] [--items 10,20,30] [--seeds 1-5]
                   [--shapes rect,L] [--time-limit 30] [--out DIR]
  scripts/sweep.py --cases examples/*/      # the bundled cases instead
"""
import argparse, json, os, subprocess, sys, time


def seeds(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(s) for s in text.split(",")]


def tier_counts(evaluation):
    out = {}
    for r in evaluation["results"]:
        if r.get("status") == "skipped":
            continue
        t = out.setdefault(r["tier"], [0, 0])
        t[1] += 1
        if r["status"] == "pass":
            t[0] += 1
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--f2s", default="build/cli/f2s")
    ap.add_argument("--items", default="10,20,30")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--shapes", default="rect,L")
    ap.add_argument("--time-limit", default="30")
    ap.add_argument("--threads", default="1")
    ap.add_argument("--seed", default="1", help="the solver's seed")
    ap.add_argument("--extra", default="", help="more f2s solve options, one string (e.g. \"--hygiene-rank 2\")")
    ap.add_argument("--out", default="/tmp/f2s-sweep")
    ap.add_argument("--cases", nargs="*", help="case folders (scene.json, constraints.json) to solve instead")
    a = ap.parse_args()
    jobs = []  # (label, scene, constraints, output folder)
    if a.cases:
        for c in a.cases:
            name = os.path.basename(os.path.normpath(c))
            jobs.append((name, os.path.join(c, "scene.json"), os.path.join(c, "constraints.json"), os.path.join(a.out, name)))
    else:
        for n in [int(x) for x in a.items.split(",")]:
            for shape in a.shapes.split(","):
                for seed in seeds(a.seeds):
                    d = os.path.join(a.out, f"n{n}_{shape}_s{seed}")
                    os.makedirs(d, exist_ok=True)
                    subprocess.run([a.f2s, "generate", "--items", str(n), "--seed", str(seed), "--shape", shape, "-o", d],
                                   check=True, capture_output=True)
                    jobs.append((f"n={n:3d} {shape:4s} seed={seed}", f"{d}/scene.json", f"{d}/constraints.json", d))
    rows = []
    for label, scene, constraints, d in jobs:
        os.makedirs(d, exist_ok=True)
        t0 = time.time()
        p = subprocess.run([a.f2s, "solve", scene, constraints, "-o", f"{d}/solved.json", "--report", f"{d}/report.json",
                            "--time-limit", a.time_limit, "--threads", a.threads, "--seed", a.seed, "-q"] + a.extra.split(),
                           capture_output=True, text=True)
        wall = time.time() - t0
        if p.returncode not in (0, 1):
            print(f"{label}: exit {p.returncode}: {p.stderr.strip()[:300]}", file=sys.stderr)
            continue
        rep = json.load(open(f"{d}/report.json"))
        b, af = tier_counts(rep["before"]), tier_counts(rep["after"])
        rows.append((label, p.returncode == 0, b, af, wall))
        fmt = lambda c: " ".join(f"T{t}:{c[t][0]}/{c[t][1]}" for t in sorted(c))
        print(f"{label}: T1 {'ok  ' if p.returncode == 0 else 'FAIL'} {wall:6.2f} s  before {fmt(b)}  after {fmt(af)}",
              flush=True)
    if not rows:
        return 1
    ok = sum(r[1] for r in rows)
    print(f"\nT1 met in {ok}/{len(rows)} runs")
    for t in range(1, 7):
        pb = sum(r[2].get(t, [0, 0])[0] for r in rows)
        pa = sum(r[3].get(t, [0, 0])[0] for r in rows)
        tot = sum(r[3].get(t, [0, 0])[1] for r in rows)
        worse = sum(1 for r in rows if r[3].get(t, [0, 0])[0] < r[2].get(t, [0, 0])[0])
        print(f"T{t}: passes {pb}/{tot} before -> {pa}/{tot} after; fewer passes than the draft in {worse} runs")
    nb = sum(sum(v[0] for v in r[2].values()) for r in rows)
    na = sum(sum(v[0] for v in r[3].values()) for r in rows)
    nt = sum(sum(v[1] for v in r[3].values()) for r in rows)
    print(f"all numeric: {nb}/{nt} before -> {na}/{nt} after ({100.0 * na / max(1, nt):.1f}%)")
    walls = sorted(r[4] for r in rows)
    print(f"wall time: median {walls[len(walls) // 2]:.2f} s, max {walls[-1]:.2f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
