#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_gain (tests/fuzz/corpus_gain/); see fuzz_gain.cpp for the
byte layout. Deterministic; rerun only to change the seeds."""
import math
import os
import random
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus_gain")


def coord(metres):
    mm = max(-2000, min(2000, int(round(metres * 1000))))
    return mm + 2000


def seed(vertices, viewpoints, rule=0, passability=0, cell=0, window=0, snap=0, range_idx=15):
    flags = rule | (passability << 2) | (cell << 3) | (window << 5) | (snap << 6)
    data = bytearray([flags, range_idx, len(vertices)])
    for (x, y, label, blocked) in vertices:
        data += struct.pack("<Bhh", label | (4 if blocked else 0), coord(x), coord(y))
    for (x, y, z) in viewpoints:
        data += struct.pack("<hhB", coord(x), coord(y), z)
    return bytes(data)


def square(labels, size=1.0):
    pts = [(-size, -size), (size, -size), (size, size), (-size, size)]
    return [(x, y, l, False) for (x, y), l in zip(pts, labels)]


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(4)
    seeds = {}
    centre = [(0.0, 0.0, 115)]
    seeds["square_passable"] = seed(square([0, 2, 0, 2]), centre)
    seeds["square_occupied"] = seed(square([1, 1, 1, 1]), centre)
    seeds["square_vertex_tie"] = seed(square([0, 0, 0, 1]), [(0.0, 0.0, 115), (1.0, 1.0, 115)],
                                      cell=1)
    seeds["square_outside_viewpoint"] = seed(square([0, 1, 1, 0]), [(1.5, 0.0, 115)], rule=2)
    gap = [(-1, -1, 1, False), (1, -1, 1, False), (1, -0.5, 0, False), (1, 0.5, 2, False),
           (1, 1, 1, False), (-1, 1, 1, False)]
    for rule in range(3):
        for passability in range(2):
            seeds[f"gap_rule{rule}_pass{passability}"] = seed(gap, centre, rule, passability)
    slit = [(-2, -1, 1, False), (2, -1, 0, False), (2, 1, 0, False), (0.1, 1, 1, False),
            (0.1, -0.5, 1, False), (-0.1, -0.5, 1, False), (-0.1, 1, 1, False), (-2, 1, 1, False)]
    for rule in range(3):
        seeds[f"slit_rule{rule}"] = seed(slit, [(-1.5, 0.3, 115), (0.0, 1.0, 115)], rule,
                                         range_idx=20)
    seeds["bow_tie"] = seed([(0, 0, 0, False), (1.5, 1.5, 0, False), (1.5, 0, 1, False),
                             (0, 1.5, 2, False)], [(0.75, 0.75, 115), (0.2, 0.75, 60)])
    seeds["empty"] = seed([], centre)
    seeds["point"] = seed([(0.3, 0.3, 1, False)], centre)
    seeds["segment"] = seed([(-1, 0, 1, False), (1, 0, 0, False)], centre)
    seeds["collinear"] = seed([(-1, 0, 0, False), (0, 0, 1, False), (1, 0, 0, False)], centre)
    seeds["windowed"] = seed(square([0, 2, 3, 0], 0.6), centre, window=1)
    # Star polygons on the 150 mm grid (cell centres of 0.3 m cells lie on it).
    for k in range(4):
        n = 6 + 4 * k
        angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(n))
        verts = []
        for a in angles:
            r = rng.uniform(0.4, 1.9)
            verts.append((round(r * math.cos(a) / 0.15) * 0.15, round(r * math.sin(a) / 0.15) * 0.15,
                          rng.randrange(4), rng.random() < 0.1))
        vps = [(verts[0][0], verts[0][1], 115), (0.15, 0.15, 115), (rng.uniform(-2, 2), 0.0, 200)]
        seeds[f"star_{k}"] = seed(verts, vps, rule=k % 3, cell=2 + (k % 2), snap=3)
    # Skyline on a 0.3 m grid: edges through cell centres.
    heights = [2, 4, 4, 1, 3, 5, 2]
    verts = [(-1.05, -1.05)]
    x, prev = -1.05, 0
    for h in heights:
        if h != prev:
            verts += [(x, -1.05 + 0.3 * prev), (x, -1.05 + 0.3 * h)]
        prev = h
        x += 0.3
    verts += [(x, -1.05 + 0.3 * prev), (x, -1.05)]
    uniq = []
    for v in verts:
        if not uniq or uniq[-1] != v:
            uniq.append(v)
    if uniq[0] == uniq[-1]:
        uniq.pop()
    uniq.reverse()
    sky = [(vx, vy, rng.randrange(4), False) for (vx, vy) in uniq]
    seeds["skyline"] = seed(sky, [(-0.15, -0.75, 115), (-1.05, -1.05, 115), (0.45, 0.15, 115)],
                            cell=2, snap=3)
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)
    print(f"wrote {len(seeds)} seeds to {OUT}")


if __name__ == "__main__":
    main()
