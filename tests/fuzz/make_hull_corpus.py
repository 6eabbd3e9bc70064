#!/usr/bin/env python3
"""Writes the seed corpus of fuzz_hull (tests/fuzz/corpus_hull/); see fuzz_hull.cpp for the
byte layout. Deterministic; rerun only to change the seeds."""
import math
import os
import random
import struct

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus_hull")


def header(r_idx, cell_idx, gap_idx, perm, mode):
    return bytes([r_idx, cell_idx, gap_idx, perm, mode])


def lattice_seed(keep, r_idx=3, cell_idx=3, gap_idx=2):
    data = bytearray(header(r_idx, cell_idx, gap_idx, 0, 0))
    for i in range(0, 11):
        for j in range(0, 11):
            if keep(i, j):
                label = 1 if (i in (0, 10) or j in (0, 10)) else (i * 7 + j) % 4
                data += struct.pack("<Bbb", label, 4 * i - 20, 4 * j - 20)
    return bytes(data)


def mm_seed(points, r_idx=3, cell_idx=0, gap_idx=2, perm=0):
    data = bytearray(header(r_idx, cell_idx, gap_idx, perm, 1))
    for (x, y, label) in points:
        data += struct.pack("<Bhh", label, x, y)
    return bytes(data)


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(7)
    seeds = {}
    seeds["empty"] = header(3, 3, 2, 0, 0)
    seeds["notched_square"] = lattice_seed(lambda i, j: not (4 <= i <= 6 and j >= 6))
    seeds["l_shape"] = lattice_seed(lambda i, j: i <= 3 or j <= 3, cell_idx=0)
    # gap_idx 7: the 1.2 m gap (7 mod 5) with the chain measure ((7 / 5) odd).
    seeds["l_shape_chain"] = lattice_seed(lambda i, j: i <= 3 or j <= 3, cell_idx=0, gap_idx=7)
    seeds["collinear"] = mm_seed([(100 * k, -50 * k, k % 4) for k in range(20)])
    seeds["duplicates"] = mm_seed([(1000, 1000, k % 4) for k in range(12)] + [(2000, 1000, 0)])
    circle = [(x, y, (x + y) % 4) for x in range(-5, 6) for y in range(-5, 6) if x * x + y * y == 25]
    seeds["cocircular"] = mm_seed(circle, r_idx=0, perm=5)
    seeds["random_mm"] = mm_seed(
        [(rng.randint(-30000, 30000), rng.randint(-30000, 30000), rng.randint(0, 3))
         for _ in range(300)], r_idx=2, cell_idx=2, gap_idx=3, perm=17)
    wide = bytearray(header(5, 4, 4, 9, 2))
    for _ in range(100):
        wide += struct.pack("<Bii", rng.randint(0, 3), rng.randint(-2**31, 2**31 - 1),
                            rng.randint(-2**31, 2**31 - 1))
    seeds["wide"] = bytes(wide)
    raw = bytearray(header(3, 1, 2, 23, 3))
    for v in (0.0, -0.0, math.inf, -math.inf, math.nan, 1e6, -1e6, 1e6 + 1, 5e-324, 1.5, 2.5):
        raw += struct.pack("<Bdd", 0, v, 1.0) + struct.pack("<Bdd", 1, 2.0, v)
    seeds["raw_doubles"] = bytes(raw)
    mixed = bytearray(header(4, 2, 1, 3, 4))
    for k in range(60):
        enc = k % 4
        label = (enc << 2) | (k % 4)
        if enc == 0:
            mixed += struct.pack("<Bbb", label, rng.randint(-8, 8), rng.randint(-8, 8))
        elif enc == 1:
            mixed += struct.pack("<Bhh", label, rng.randint(-3000, 3000), rng.randint(-3000, 3000))
        elif enc == 2:
            mixed += struct.pack("<Bii", label, rng.randint(-3000, 3000), rng.randint(-3000, 3000))
        else:
            mixed += struct.pack("<Bdd", label, rng.uniform(-2, 2), rng.uniform(-2, 2))
    seeds["mixed"] = bytes(mixed)
    for name, data in seeds.items():
        with open(os.path.join(OUT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
