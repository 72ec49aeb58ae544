#!/usr/bin/python3
"""Writes the grid maps of benchmarks/trrt_grid.cpp: cost grids as CSV and ROS map_server maps
(YAML + PGM) with walls, furniture and doorways, all at 5 cm, with start/goal queries.

    /usr/bin/python3 scripts/make_grid_maps.py OUT_DIR [--queries N] [--seed S]

OUT_DIR/maps.txt lists one map per line: "name csv FILE RESOLUTION X0 Y0" or "name map FILE.yaml".
OUT_DIR/<name>.queries holds N lines "XS YS XG YG": start and goal in free cells of low cost, at
least 0.3 m from any obstacle, at least half the map's diagonal apart, connected through free cells.
People are asymmetric Gaussians (Eq. 1 style: 1.0 m spread ahead, 0.5 m behind and to the sides,
amplitude 1), summed; in the PGM maps their cost is a grey level (occupancy p = cost, kept below
occupied_thresh), obstacles are black. Deterministic for a given seed. Needs python3-numpy.
"""
import argparse
import math
import os
from collections import deque

import numpy as np

R = 0.05  # metres per cell


def grid(width_m, height_m):
    rows, cols = int(round(height_m / R)), int(round(width_m / R))
    ys = (np.arange(rows) + 0.5) * R
    xs = (np.arange(cols) + 0.5) * R
    return np.meshgrid(xs, ys)  # X[k, j], Y[k, j]: row k along y


def people_cost(X, Y, people):
    """Sum of asymmetric Gaussians; a person is (x, y, facing angle in radians)."""
    cost = np.zeros_like(X)
    for (px, py, facing) in people:
        dx, dy = X - px, Y - py
        ahead = dx * math.cos(facing) + dy * math.sin(facing)
        side = -dx * math.sin(facing) + dy * math.cos(facing)
        s_ahead = np.where(ahead >= 0.0, 1.0, 0.5)
        cost += np.exp(-(ahead ** 2) / (2 * s_ahead ** 2) - side ** 2 / (2 * 0.5 ** 2))
    return cost


def random_people(rng, n, width, height, margin=1.5):
    return [(rng.uniform(margin, width - margin), rng.uniform(margin, height - margin),
             rng.uniform(-math.pi, math.pi)) for _ in range(n)]


def box(obstacle, X, Y, x0, y0, x1, y1):
    obstacle |= (X >= x0) & (X <= x1) & (Y >= y0) & (Y <= y1)


def walls(obstacle, X, Y, width, height, t=0.15):
    box(obstacle, X, Y, 0, 0, width, t)
    box(obstacle, X, Y, 0, height - t, width, height)
    box(obstacle, X, Y, 0, 0, t, height)
    box(obstacle, X, Y, width - t, 0, width, height)


def inner_wall(obstacle, X, Y, axis, across, length, doorways):
    """A wall across [across[0], across[1]] in `axis` ("x": the wall runs along y), from 0 to
    length, open on each (start, end) of doorways (in increasing order)."""
    start = 0.0
    for d0, d1 in doorways + [(length, length)]:
        if axis == "x":
            box(obstacle, X, Y, across[0], start, across[1], d0)
        else:
            box(obstacle, X, Y, start, across[0], d0, across[1])
        start = d1


# ---- The map kinds: (cost, obstacle) on the grid.

def room(rng, n, size):
    X, Y = grid(size, size)
    return people_cost(X, Y, random_people(rng, n, size, size)), np.zeros_like(X, dtype=bool)


def bumps(rng, size=12.0, count=40):
    X, Y = grid(size, size)
    cost = np.zeros_like(X)
    for _ in range(count):
        cx, cy = rng.uniform(1, size - 1, 2)
        s, a = rng.uniform(0.3, 0.8), rng.uniform(0.5, 1.5)
        cost += a * np.exp(-((X - cx) ** 2 + (Y - cy) ** 2) / (2 * s * s))
    return cost, np.zeros_like(X, dtype=bool)


def corridor(rng, length=20.0, width=4.0):
    X, Y = grid(length, width)
    obstacle = np.zeros_like(X, dtype=bool)
    box(obstacle, X, Y, 0, 0, length, 0.2)
    box(obstacle, X, Y, 0, width - 0.2, length, width)
    people = [(rng.uniform(3, length - 3), rng.uniform(0.8, width - 0.8), rng.choice([0.0, math.pi]))
              for _ in range(6)]
    return people_cost(X, Y, people), obstacle


def office(rng, width=16.0, height=12.0):
    X, Y = grid(width, height)
    obstacle = np.zeros_like(X, dtype=bool)
    walls(obstacle, X, Y, width, height)
    # An inner wall at x = 8 with two doorways (0.9 m).
    inner_wall(obstacle, X, Y, "x", (7.9, 8.1), height, [(3.0, 3.9), (8.5, 9.4)])
    for _ in range(10):  # desks
        x, y = rng.uniform(1, width - 2.5), rng.uniform(1, height - 2)
        if abs(x + 0.8 - 8.0) < 1.5:
            continue
        box(obstacle, X, Y, x, y, x + 1.6, y + 0.8)
    return people_cost(X, Y, random_people(rng, 5, width, height)), obstacle


def apartment(rng, width=20.0, height=15.0):
    X, Y = grid(width, height)
    obstacle = np.zeros_like(X, dtype=bool)
    walls(obstacle, X, Y, width, height)
    # Four rooms: walls at x = 10 and y = 7.5, a doorway in each half-wall.
    inner_wall(obstacle, X, Y, "x", (9.9, 10.1), height, [(3.0, 3.9), (11.0, 11.9)])
    inner_wall(obstacle, X, Y, "y", (7.4, 7.6), width, [(4.0, 4.9), (15.0, 15.9)])
    for _ in range(12):  # furniture: tables, sofas, beds
        w, h = rng.uniform(0.6, 2.0), rng.uniform(0.6, 1.6)
        x, y = rng.uniform(0.5, width - w - 0.5), rng.uniform(0.5, height - h - 0.5)
        if abs(x + w / 2 - 10) < w / 2 + 1.2 or abs(y + h / 2 - 7.5) < h / 2 + 1.2:
            continue  # keep the doorways' approaches clear
        box(obstacle, X, Y, x, y, x + w, y + h)
    return people_cost(X, Y, random_people(rng, 6, width, height)), obstacle


def warehouse(rng, size=20.0):
    X, Y = grid(size, size)
    obstacle = np.zeros_like(X, dtype=bool)
    walls(obstacle, X, Y, size, size)
    for k in range(6):  # shelf rows with aisles, each row broken once
        x = 2.5 + 2.7 * k
        gap = rng.uniform(5, 15)
        box(obstacle, X, Y, x, 2.0, x + 0.8, gap)
        box(obstacle, X, Y, x, gap + 1.2, x + 0.8, size - 2.0)
    return people_cost(X, Y, random_people(rng, 4, size, size)), obstacle


# ---- Queries

def distance_to_obstacle_ok(obstacle, clearance_cells):
    """Cells at least clearance_cells (Chebyshev) from every obstacle cell and from the border."""
    ok = ~obstacle
    rows, cols = obstacle.shape
    c = clearance_cells
    padded = np.pad(obstacle, c, constant_values=True)
    for dk in range(-c, c + 1):
        for dj in range(-c, c + 1):
            ok &= ~padded[c + dk:c + dk + rows, c + dj:c + dj + cols]
    return ok


def components(free):
    label = -np.ones(free.shape, dtype=np.int64)
    n = 0
    for k0, j0 in zip(*np.nonzero(free)):
        if label[k0, j0] >= 0:
            continue
        label[k0, j0] = n
        queue = deque([(k0, j0)])
        while queue:
            k, j = queue.popleft()
            for dk, dj in ((1, 0), (-1, 0), (0, 1), (0, -1)):
                a, b = k + dk, j + dj
                if 0 <= a < free.shape[0] and 0 <= b < free.shape[1] and free[a, b] and label[a, b] < 0:
                    label[a, b] = n
                    queue.append((a, b))
        n += 1
    return label


def queries(rng, cost, obstacle, n):
    rows, cols = cost.shape
    free = ~obstacle
    label = components(free)
    ok = distance_to_obstacle_ok(obstacle, int(round(0.3 / R))) & (np.nan_to_num(cost, nan=9.0) < 0.2)
    cells = np.argwhere(ok)
    diagonal = math.hypot(rows * R, cols * R)
    out = []
    while len(out) < n:
        a, b = cells[rng.integers(len(cells))], cells[rng.integers(len(cells))]
        if label[tuple(a)] != label[tuple(b)]:
            continue
        pa = ((a[1] + 0.5) * R, (a[0] + 0.5) * R)
        pb = ((b[1] + 0.5) * R, (b[0] + 0.5) * R)
        if math.dist(pa, pb) < 0.5 * diagonal:
            continue
        out.append(pa + pb)
    return out


# ---- Writers

def write_csv(path, cost, obstacle):
    values = np.where(obstacle, np.nan, cost)
    np.savetxt(path, values, fmt="%.6g", delimiter=",")


def write_map(directory, name, cost, obstacle):
    occupancy = np.clip(cost, 0.0, 0.6)  # people stay below occupied_thresh (0.65)
    pixels = np.round(255.0 * (1.0 - occupancy)).astype(np.uint8)
    pixels = np.minimum(pixels, 254)  # map_server's free white
    pixels[obstacle] = 0
    rows, cols = pixels.shape
    with open(os.path.join(directory, name + ".pgm"), "wb") as f:
        f.write(b"P5\n# %s: make_grid_maps.py\n%d %d\n255\n" % (name.encode(), cols, rows))
        f.write(np.flipud(pixels).tobytes())  # the image's top row is the grid's last
    with open(os.path.join(directory, name + ".yaml"), "w") as f:
        f.write("image: %s.pgm\nresolution: %g\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (name, R))
    # The cost the planner sees (occupancy of the written pixels), for the queries.
    seen = (255.0 - pixels) / 255.0
    return np.where(seen > 0.65, np.nan, seen), seen > 0.65


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--queries", type=int, default=8)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    if args.queries < 1:
        parser.error("--queries must be >= 1")
    os.makedirs(args.out, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    kinds = [
        ("room3", "csv", lambda: room(rng, 3, 10.0)),
        ("room5", "csv", lambda: room(rng, 5, 12.0)),
        ("bumps", "csv", lambda: bumps(rng)),
        ("corridor", "csv", lambda: corridor(rng)),
        ("office", "map", lambda: office(rng)),
        ("apartment", "map", lambda: apartment(rng)),
        ("warehouse", "map", lambda: warehouse(rng)),
    ]
    manifest = []
    for name, kind, make in kinds:
        cost, obstacle = make()
        if kind == "csv":
            write_csv(os.path.join(args.out, name + ".csv"), cost, obstacle)
            manifest.append("%s csv %s.csv %g 0 0" % (name, name, R))
        else:
            cost, obstacle = write_map(args.out, name, cost, obstacle)
            manifest.append("%s map %s.yaml" % (name, name))
        with open(os.path.join(args.out, name + ".queries"), "w") as f:
            for q in queries(rng, cost, obstacle, args.queries):
                f.write("%.3f %.3f %.3f %.3f\n" % q)
        print("%s: %d x %d cells, %.1f%% obstacle" % (name, cost.shape[1], cost.shape[0], 100.0 * obstacle.mean()))
    with open(os.path.join(args.out, "maps.txt"), "w") as f:
        f.write("\n".join(manifest) + "\n")


if __name__ == "__main__":
    main()
