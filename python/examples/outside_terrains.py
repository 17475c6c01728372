#!/usr/bin/env python3
"""Walk foothold's planners over terrain that is none of its families.

The learned planner's shipped model was trained on the ten terrain families
of `foothold gauntlet`. This example draws eight other kinds of ground with
numpy, builds a foothold.Map from each array and walks the hexapod over it
with every planner, so a reader can see how the model fares on ground it
never saw, and how to walk a terrain of their own:

  gravel        dense small domes, 3-10 mm high, 12-24 mm across
  cobbles       cells of random height (+-1 cm) with 12 mm deep grooves
  logs          half-cylinders 2-4 cm in radius lying across the path
  tiles         square tiles 8-14 cm with random heights 0-3 cm
  side-slope    a cross slope of 8-12 deg with 8 mm bumps
  slats         bars 3-4.5 cm wide across the path, gaps 2-3 cm, 4 cm deep
  diagonal-slats the same bars at 45 deg to the path
  grate         bars 1.5-2.5 cm wide, gaps 1.5-2.5 cm, 4 cm deep

Each terrain is 2 m x 2 m at 5 mm cells, flat for the first 0.5 m where the
robot starts; the walk is "forward 1.0". Scene s of a kind is drawn from
numpy's generator seeded with (kind number, s), so a scene is the same on
every machine and for every planner.

usage: outside_terrains.py [--scenes N] [--kinds a,b] [--planners a,b]
                           [--seed S] [--map-source truth|sensor] [--jobs N]
                           [--csv OUT.csv]
"""

import argparse
import concurrent.futures
import csv
import functools
import os
import sys

import numpy as np

import foothold

RESOLUTION = 0.005
SIZE = 2.0
START_AREA = 0.5  # flat ground the robot starts on [m of x]


def _grid():
    n = int(round(SIZE / RESOLUTION)) + 1
    x = np.arange(n) * RESOLUTION
    return np.meshgrid(x, x)  # X along columns, Y along rows


def _patch(X, cx, cy, radius):
    """Row and column slices of the cells within `radius` of (cx, cy) in x and y."""
    n = X.shape[0]
    lo = lambda c: max(0, int((c - radius) / RESOLUTION))
    hi = lambda c: min(n, int((c + radius) / RESOLUTION) + 2)
    return slice(lo(cy), hi(cy)), slice(lo(cx), hi(cx))


def gravel(rng, X, Y):
    z = np.zeros_like(X)
    for _ in range(6000):
        cx, cy = rng.uniform(0.0, SIZE, 2)
        r, h = rng.uniform(0.006, 0.012), rng.uniform(0.003, 0.01)
        p = _patch(X, cx, cy, r)
        d2 = (X[p] - cx) ** 2 + (Y[p] - cy) ** 2
        dome = np.where(d2 < r * r, h * np.sqrt(np.clip(1 - d2 / (r * r), 0, 1)), 0)
        z[p] = np.maximum(z[p], dome)
    z[X < START_AREA] = 0.0
    return z


def cobbles(rng, X, Y):
    # Each centre claims the cells within 20 cm of it; with 300 centres per
    # square metre every cell has its two nearest centres far closer.
    centres = rng.uniform(0.0, SIZE, (1200, 2))
    nearest = np.full(X.shape, np.inf)
    second = np.full(X.shape, np.inf)
    owner = np.zeros(X.shape, dtype=int)
    for k, (cx, cy) in enumerate(centres):
        p = _patch(X, cx, cy, 0.2)
        d = np.hypot(X[p] - cx, Y[p] - cy)
        closer = d < nearest[p]
        second[p] = np.where(closer, nearest[p], np.minimum(second[p], d))
        owner[p] = np.where(closer, k, owner[p])
        nearest[p] = np.minimum(nearest[p], d)
    z = rng.uniform(-0.01, 0.01, len(centres))[owner]
    z = np.where(second - nearest < 0.006, z - 0.012, z)  # the grooves between cells
    z[X < START_AREA] = 0.0
    return z


def logs(rng, X, Y):
    z = np.zeros_like(X)
    x = START_AREA + rng.uniform(0.02, 0.08)
    while x < SIZE - 0.1:
        r = rng.uniform(0.02, 0.04)
        z = np.maximum(z, np.sqrt(np.clip(r * r - (X - x) ** 2, 0, None)))
        x += rng.uniform(0.12, 0.22)
    return z


def tiles(rng, X, Y):
    side = rng.uniform(0.08, 0.14)
    heights = rng.uniform(0.0, 0.03, (int(SIZE / side) + 2,) * 2)
    z = heights[(Y / side).astype(int), (X / side).astype(int)]
    z[X < START_AREA] = 0.0
    return z


def side_slope(rng, X, Y):
    plane = np.tan(np.radians(rng.uniform(8.0, 12.0))) * (Y - SIZE / 2)
    bumps = 0.008 * np.sin(40 * X + rng.uniform(0, 6)) * np.cos(33 * Y + rng.uniform(0, 6))
    return np.where(X < START_AREA, plane, plane + bumps)


def _bars(rng, u, X, width, gap):
    w, g = rng.uniform(*width), rng.uniform(*gap)
    return np.where((X > START_AREA) & (u % (w + g) > w), -0.04, 0.0)


def slats(rng, X, Y):
    return _bars(rng, X - START_AREA, X, (0.03, 0.045), (0.02, 0.03))


def diagonal_slats(rng, X, Y):
    return _bars(rng, (X + Y) / np.sqrt(2), X, (0.03, 0.045), (0.02, 0.03))


def grate(rng, X, Y):
    return _bars(rng, X - START_AREA, X, (0.015, 0.025), (0.015, 0.025))


KINDS = {
    "gravel": gravel,
    "cobbles": cobbles,
    "logs": logs,
    "tiles": tiles,
    "side-slope": side_slope,
    "slats": slats,
    "diagonal-slats": diagonal_slats,
    "grate": grate,
}


@functools.lru_cache(maxsize=None)
def scene(kind, index):
    """Scene `index` of `kind` as a foothold.Map (drawn once, shared by the planners)."""
    rng = np.random.default_rng([list(KINDS).index(kind), index])
    X, Y = _grid()
    return foothold.Map(KINDS[kind](rng, X, Y), resolution=RESOLUTION, origin=(0.0, 0.0))


def walk_one(task):
    kind, index, planner, seed, map_source = task
    result = foothold.walk(scene(kind, index), planner=planner, path="forward 1.0", seed=seed,
                           map_source=map_source, record_trajectory=False)
    s = result.summary
    return {
        "kind": kind,
        "scene": index,
        "planner": planner,
        "map_source": s["map_source"],
        "outcome": "fell" if s["fell"] else ("completed" if s["completed"] else "stopped"),
        "fall_cause": s["fall_cause"]["class"] if s["fall_cause"] else "",
        "mean_slip": s["mean_slip"],
        "steps_not_achievable": s["steps_not_achievable"],
    }


def parse_list(text, known, what):
    items = [t.strip() for t in text.split(",")]
    for t in items:
        if t not in known:
            sys.exit(f"outside_terrains.py: unknown {what} '{t}' (known: {', '.join(known)})")
    return items


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", type=int, default=3, help="scenes per kind (default 3)")
    ap.add_argument("--kinds", default=",".join(KINDS), help="comma-separated kinds (default all)")
    ap.add_argument("--planners", default="heuristic,learned,nominal",
                    help="comma-separated planners (default heuristic,learned,nominal)")
    ap.add_argument("--seed", type=int, default=1, help="walk seed (default 1)")
    ap.add_argument("--map-source", choices=("truth", "sensor"), default="truth",
                    help="what the planners read: the terrain itself (default) or the CAS map "
                    "the structured-light sensor builds during the walk")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                    help="walks at once (default: one per core)")
    ap.add_argument("--csv", help="also write every walk to this CSV file")
    args = ap.parse_args(argv)
    if args.scenes < 1 or args.jobs < 1:
        sys.exit("outside_terrains.py: --scenes and --jobs must be at least 1")
    kinds = parse_list(args.kinds, list(KINDS), "kind")
    planners = parse_list(args.planners, ["nominal", "random", "heuristic", "learned"], "planner")

    tasks = [(k, i, p, args.seed, args.map_source) for k in kinds for i in range(args.scenes)
             for p in planners]
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:  # walks release the GIL
        rows = list(pool.map(walk_one, tasks))

    print("kind            " + "".join(f"{p:>22}" for p in planners))
    for k in kinds:
        cells = []
        for p in planners:
            mine = [r for r in rows if r["kind"] == k and r["planner"] == p]
            falls = sum(r["outcome"] == "fell" for r in mine)
            slip = np.mean([r["mean_slip"] for r in mine])
            cells.append(f"{slip:8.4f} ({falls}/{len(mine)} fell)")
        print(f"{k:<16}" + "".join(f"{c:>22}" for c in cells))
    print("(mean slip per stance over the scenes; a fallen walk counts the stances before its fall)")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)


if __name__ == "__main__":
    main(sys.argv[1:])
