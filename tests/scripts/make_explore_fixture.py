#!/usr/bin/python3
"""Writes a synthetic but format-complete `graphgain explore` output directory for plot tests.

Usage: tests/scripts/make_explore_fixture.py OUT_DIR [--storeys]

A 20 m x 20 m room (raster 22 m x 22 m at 0.1 m, origin (-1, -1)) with an inner wall and a
doorway, a pillar and a closed closet (floor not reachable); a path through it in the startup,
local and global stages; coverage, iterations and phase times (with shadow gain times); one
snapshot (iteration 17) with a 50-node RRG, a hull and V_ch points of all four labels. With
--storeys, a second storey as `graphgain explore` writes it for a world of several: a deck over
the west half at 3 m (per-storey rasters, the trajectory's and the nodes' storey columns, V_ch's
in_band column, the snapshot's storey and per-storey maps). Only
the standard library is used, so it runs even where matplotlib is missing.
"""
import json
import math
import os
import random
import struct
import sys
import zlib

ORIGIN, RES, SIZE = (-1.0, -1.0), 0.1, 220  # 22 m square raster, one pixel per 0.1 m cell
REACHABLE, UNREACHABLE, OBSTACLE, NO_FLOOR = (170, 220, 170), (215, 215, 215), (90, 90, 90), (30, 30, 30)
UNKNOWN, FREE, OCCUPIED = (128, 128, 128), (255, 255, 255), (0, 0, 0)


def write_png(path, pixels):
    """Writes rows of (r, g, b) tuples (row 0 = north) as an 8-bit RGB PNG."""
    raw = b"".join(b"\0" + bytes(c for px in row for c in px) for row in pixels)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", len(pixels[0]), len(pixels), 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6))
                + chunk(b"IEND", b""))


def truth_at(x, y):
    """The ground truth class of the column at (x, y)."""
    if not (0 <= x < 20 and 0 <= y < 20):
        return NO_FLOOR
    if x < 0.2 or x >= 19.8 or y < 0.2 or y >= 19.8:
        return OBSTACLE  # outer walls
    if 9.9 <= x < 10.1 and not (8 <= y < 10):
        return OBSTACLE  # inner wall with a 2 m doorway
    if (x - 5) ** 2 + (y - 14) ** 2 < 0.6 ** 2:
        return OBSTACLE  # pillar
    if 15 <= x < 19.8 and 15 <= y < 19.8:
        closet_wall = x < 15.2 or y < 15.2
        return OBSTACLE if closet_wall else UNREACHABLE
    return REACHABLE


def map_at(x, y, known_x):
    """The robot's map at (x, y) when everything west of known_x has been seen."""
    t = truth_at(x, y)
    if x >= known_x or t in (NO_FLOOR, UNREACHABLE):
        return UNKNOWN
    return OCCUPIED if t == OBSTACLE else FREE


def raster(fn):
    """Rows (north first) of fn(x, y) at the cell centres."""
    return [[fn(ORIGIN[0] + (c + 0.5) * RES, ORIGIN[1] + (SIZE - r - 0.5) * RES) for c in range(SIZE)]
            for r in range(SIZE)]


def write_csv(path, header, rows):
    """Writes a CSV with a header line."""
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(f"{v:.4f}" if isinstance(v, float) else str(v) for v in row) + "\n")


def convex_hull(points):
    """Counter-clockwise convex hull (monotone chain), closing vertex not repeated."""
    pts = sorted(set(points))

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and ((out[-1][0] - out[-2][0]) * (p[1] - out[-2][1])
                                     - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0])) <= 0:
                out.pop()
            out.append(p)
        return out[:-1]

    return half(pts) + half(reversed(pts))


SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs",
                      "metrics.schema.json")


def complete_metrics(given):
    """metrics.json as docs/metrics.schema.json defines it: the given figures, and every other
    key of the schema with a neutral value of its type, in the schema's order."""
    schema = json.load(open(SCHEMA, encoding="utf-8"))

    def fill(node, value):
        if "$ref" in node:
            node = schema["$defs"][node["$ref"].split("/")[-1]]
        types = node["type"] if isinstance(node["type"], list) else [node["type"]]
        if "object" in types:
            value = value or {}
            return {k: fill(p, value.get(k)) for k, p in node["properties"].items()}
        if value is not None or "null" in types:
            return value
        if "enum" in node:
            return node["enum"][0]
        neutral = {"string": "", "boolean": False, "integer": 0, "number": 0.0, "array": []}
        return "0" * 16 if "pattern" in node else neutral[types[0]]

    return fill(schema, given)


def main():
    if len(sys.argv) not in (2, 3) or sys.argv[2:] not in ([], ["--storeys"]):
        print("usage: make_explore_fixture.py OUT_DIR [--storeys]", file=sys.stderr)
        return 2
    out, storeys = sys.argv[1], sys.argv[2:] == ["--storeys"]
    rng = random.Random(7)
    snap = os.path.join(out, "snapshots", "iter_00017")
    os.makedirs(os.path.join(out, "top"), exist_ok=True)
    os.makedirs(snap, exist_ok=True)
    with open(os.path.join(out, "top", "raster.json"), "w") as f:
        json.dump({"origin": list(ORIGIN), "resolution": RES, "width": SIZE, "height": SIZE}, f)
    write_png(os.path.join(out, "top", "truth.png"), raster(truth_at))
    write_png(os.path.join(out, "top", "map.png"), raster(lambda x, y: map_at(x, y, 16.0)))
    write_png(os.path.join(snap, "map.png"), raster(lambda x, y: map_at(x, y, 10.3)))

    # Trajectory: spin at the start, explore the west half, go through the door, global jump back.
    waypoints = [(2, 2, "local"), (8, 3, "local"), (8, 8.5, "local"), (12, 9, "local"), (14, 4, "local"),
                 (17, 10, "local"), (13, 13, "local"), (4, 17, "global"), (2, 12, "local")]
    traj, t, pos = [], 0.0, (2.0, 2.0)
    for k in range(100):
        traj.append((t, pos[0], pos[1], 0.75, k * 0.0628, "startup"))
        t += 0.05
    for wx, wy, stage in waypoints[1:]:
        dist = math.hypot(wx - pos[0], wy - pos[1])
        yaw = math.atan2(wy - pos[1], wx - pos[0])
        for s in range(int(dist / 0.025)):
            f = s * 0.025 / dist
            traj.append((t, pos[0] + f * (wx - pos[0]), pos[1] + f * (wy - pos[1]), 0.75, yaw, stage))
            t += 0.05
        pos = (wx, wy)
    write_csv(os.path.join(out, "trajectory.csv"), ["t_s", "x", "y", "z", "yaw", "stage"],
              [(round(a, 2), x, y, z, yaw, st) for a, x, y, z, yaw, st in traj])
    sim_time = traj[-1][0]

    cov, dist_m = [], 0.0
    for k in range(int(sim_time / 0.5)):
        ts = k * 0.5
        obs = 0.97 * (1 - math.exp(-ts / 20))
        floor = min(1.0, 1.0 * (1 - math.exp(-ts / 30)))
        dist_m = ts * 0.5
        cov.append((ts, round(obs, 5), round(floor, 5), round(obs * 1100, 2), round(dist_m, 3)))
    write_csv(os.path.join(out, "coverage.csv"), ["t_s", "observed", "floor", "explored_volume_m3", "distance_m"],
              cov)
    t95 = -20 * math.log(1 - 0.95 / 0.97)  # when observed coverage crosses 95 %; it never reaches 99 %

    iters, phases = [], []
    for i in range(40):
        stage = "global" if i in (28, 29) else "local"
        outcome = "global_plan" if stage == "global" else ("no_gain" if i == 27 else "local_plan")
        nodes = 30 + rng.randint(0, 40)
        iters.append((i, round(2.5 + i * sim_time / 41, 2), stage, nodes, nodes + rng.randint(5, 30),
                      rng.randint(0, 20), rng.randint(0, 15), rng.randint(0, 8), rng.randint(0, 12),
                      -1 if outcome == "no_gain" else rng.randint(0, nodes - 1),
                      round(rng.uniform(5, 80), 3), round(rng.uniform(1, 20), 3), outcome))
        hull_ms, gain_ms = rng.uniform(1, 4), rng.uniform(2, 8)
        phases.append((i, round(rng.uniform(3, 6), 3), round(rng.uniform(10, 40), 3), round(hull_ms, 3),
                       round(gain_ms, 3), round(0.4 * (hull_ms + gain_ms), 3), round(rng.uniform(0.5, 2), 3),
                       round(rng.uniform(0.05, 0.3), 3), round(rng.uniform(50, 120), 3) if stage == "global" else 0.0))
    write_csv(os.path.join(out, "iterations.csv"),
              ["iteration", "t_s", "stage", "nodes", "edges", "failures_occupied", "failures_unknown",
               "failures_beyond_window", "carried_vch", "best_node", "best_gain_m3", "best_score", "outcome"], iters)
    write_csv(os.path.join(out, "phase_times.csv"),
              ["iteration", "scan_ms", "tree_ms", "hull_ms", "gain_ms", "final_gain_ms", "shadow_gain_ms",
               "selection_ms", "global_ms"], phases)

    # Snapshot 17: the robot at (8, 6) in the west room, window 12 m x 12 m around it.
    robot, window = (8.0, 6.0), (2.0, 0.0, 14.0, 12.0)
    nodes = [(robot[0], robot[1], -1)]
    while len(nodes) < 50:
        x, y = rng.uniform(1, 9.6), rng.uniform(0.6, 11.5)
        if truth_at(x, y) != REACHABLE or math.hypot(x - 5, y - 14) < 1.2:
            continue
        parent = min(range(len(nodes)), key=lambda k: math.hypot(nodes[k][0] - x, nodes[k][1] - y))
        nodes.append((x, y, parent))
    rows = []
    for k, (x, y, parent) in enumerate(nodes):
        graph = max(0.0, 40 * math.exp(-((x - 9.5) ** 2 + (y - 9) ** 2) / 6) + rng.uniform(0, 3))
        unknown = max(0.0, 30 * math.exp(-((x - 2) ** 2 + (y - 11) ** 2) / 8) + rng.uniform(0, 3))
        rows.append((k, round(x, 3), round(y, 3), 0.75, parent, round(graph, 3), round(unknown, 3),
                     round(graph / (1 + 0.2 * math.hypot(x - robot[0], y - robot[1])), 3)))
    best = max(range(len(rows)), key=lambda k: rows[k][7])
    write_csv(os.path.join(snap, "nodes.csv"),
              ["node", "x", "y", "z", "parent", "graph_gain_m3", "unknown_gain_m3", "score"], rows)
    edges = [(p, k) for k, (_, _, p) in enumerate(nodes) if p >= 0] + [(3, 9), (12, 20), (5, 31)]
    write_csv(os.path.join(snap, "edges.csv"), ["a", "b"], edges)
    vch = [(round(x, 3), round(y, 3), "successful", 0) for x, y, _ in nodes[1:20]]
    vch += [(round(x, 3), 11.8, "beyond_window", 0) for x in (3.0, 5.0, 7.5)]
    vch += [(9.85, round(y, 3), "occupied", c) for y, c in ((2.0, 0), (4.0, 1), (6.0, 0), (11.0, 1))]
    vch += [(0.3, round(y, 3), "occupied", 0) for y in (3.0, 7.0)]
    vch += [(round(x, 3), round(y, 3), "unknown", c) for x, y, c in ((10.3, 8.5, 0), (10.3, 9.5, 1), (6.0, 11.3, 1))]
    write_csv(os.path.join(snap, "vch.csv"), ["x", "y", "label", "carried"], vch)
    labels = {(x, y): lab for x, y, lab, _ in vch}
    hull = [(x, y, labels[(x, y)], 1 if labels[(x, y)] in ("unknown", "beyond_window") else 0)
            for x, y in convex_hull([(x, y) for x, y, _, _ in vch])]
    write_csv(os.path.join(snap, "hull.csv"), ["x", "y", "label", "passable"], hull)
    with open(os.path.join(snap, "snapshot.json"), "w") as f:
        json.dump({"iteration": 17, "t_s": iters[17][1], "robot": [robot[0], robot[1], 0.75, 0.6],
                   "method": "graph", "best_node": best, "window": list(window)}, f)

    metrics = complete_metrics({
        "method": "graph", "world": "fixture_room", "seed": 42, "completed": True,
        "termination_reason": "no_candidates", "sim_time_s": sim_time,
        "observed_coverage": cov[-1][1], "floor_coverage": cov[-1][2], "graph_reach": 0.93,
        "distance_m": cov[-1][4], "collisions": 0, "time_to_95_s": round(t95, 2),
        "time_to_99_s": None, "max_speed_mps": 2.0, "replan_period_s": 2.0,
        "wall": {"sim_speed": 12.5}})
    if storeys:
        add_storey(out, snap, metrics)
    with open(os.path.join(out, "metrics.json"), "w") as f:
        json.dump(metrics, f, indent=2)
    return 0


def rewrite_csv(path, column, value):
    """Adds `column` to a CSV written above, with value(row number from 0, fields) per row."""
    with open(path) as f:
        rows = [line.rstrip("\n").split(",") for line in f]
    with open(path, "w") as f:
        f.write(",".join(rows[0] + [column]) + "\n")
        for k, r in enumerate(rows[1:]):
            f.write(",".join(r + [str(value(k, r))]) + "\n")


def add_storey(out, snap, metrics):
    """Turns the fixture into a world of two storeys: the room (storey 0) and a deck over its
    west half (storey 1), which the robot drives on for the last third of its path."""
    def deck(x, y):
        return REACHABLE if 0.2 <= x < 9.8 and 0.2 <= y < 19.8 else NO_FLOOR
    top = os.path.join(out, "top")
    write_png(os.path.join(top, "truth_storey_0.png"), raster(truth_at))
    write_png(os.path.join(top, "truth_storey_1.png"), raster(deck))
    write_png(os.path.join(top, "map_storey_0.png"), raster(lambda x, y: map_at(x, y, 16.0)))
    write_png(os.path.join(top, "map_storey_1.png"),
              raster(lambda x, y: FREE if deck(x, y) == REACHABLE and x < 6 else UNKNOWN))
    for k in (0, 1):
        write_png(os.path.join(snap, f"map_storey_{k}.png"), raster(lambda x, y: map_at(x, y, 10.3 - 4 * k)))
    traj = os.path.join(out, "trajectory.csv")
    samples = sum(1 for _ in open(traj)) - 1
    rewrite_csv(traj, "storey", lambda k, r: 1 if k >= 2 * samples // 3 else 0)
    rewrite_csv(os.path.join(snap, "nodes.csv"), "storey", lambda k, r: 1 if k % 5 == 4 else 0)
    vch_rows = sum(1 for _ in open(os.path.join(snap, "vch.csv"))) - 1
    rewrite_csv(os.path.join(snap, "vch.csv"), "in_band", lambda k, r: 0 if k >= vch_rows - 3 else 1)
    path = os.path.join(snap, "snapshot.json")
    js = json.load(open(path))
    js.update({"storey": 0, "storeys": 2})
    with open(path, "w") as f:
        json.dump(js, f)
    metrics["storeys"] = [
        {"storey": 0, "mean_ground_z": 0.0, "reachable_area_m2": 330.0, "observed_coverage": 0.97,
         "graph_reach": 0.93, "visited": True},
        {"storey": 1, "mean_ground_z": 3.0, "reachable_area_m2": 180.0, "observed_coverage": 0.4,
         "graph_reach": 0.2, "visited": True}]


if __name__ == "__main__":
    sys.exit(main())
