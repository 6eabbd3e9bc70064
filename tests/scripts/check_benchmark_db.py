#!/usr/bin/python3
"""Checks a benchmark database made by ompl_benchmark_statistics from graphgain's logs.

  check_benchmark_db.py schema DB RUNS [STATUS...]   Planner Arena's tables and columns, RUNS
                                                       rows, and (optionally) these status values
                                                       in run order.
  check_benchmark_db.py same DB_A DB_B               The same runs (experiment, planner, every
                                                       column but the wall-clock ones) and the
                                                       same progress samples.
  check_benchmark_db.py runtime DB PROBLEMS RUNS PLANNER...
                                                     A planner run-time database: Planner Arena's
                                                     tables, PROBLEMS experiments, RUNS runs of
                                                     each PLANNER on each, ExplorationRRG's
                                                     columns and progress rows.
  check_benchmark_db.py same_rrg DB_A DB_B           ExplorationRRG's runs have the same graph,
                                                     failures and best gain in both.
"""
import sqlite3
import sys

# Planner Arena reads these tables and columns (see docs: "Schema / columns the apps expect").
EXPECTED = {
    "experiments": ["id", "name", "totaltime", "timelimit", "memorylimit", "runcount", "version",
                    "hostname", "cpuinfo", "date", "seed", "setup"],
    "plannerConfigs": ["id", "name", "settings"],
    "runs": ["id", "experimentid", "plannerid", "status", "time", "memory", "solved", "seed",
             "observed_coverage", "floor_coverage", "graph_reach", "explored_volume", "distance",
             "sim_time", "time_to_95", "time_to_99", "collisions", "iterations", "gain_time",
             "shadow_gain_time", "termination_reason", "completed"],
    "progress": ["runid", "time", "observed_coverage", "explored_volume", "distance"],
    "enums": ["name", "value", "description"],
}
# Planner run-time runs: OMPL's own columns, then what ExplorationRRG and the post-run event add.
RUNTIME_RUNS = ["id", "experimentid", "plannerid", "status", "time", "memory", "solved",
                "graph_states", "graph_motions", "valid_segment_fraction", "expansion_failures",
                "occupied_failures", "unknown_failures", "beyond_window_failures", "hull_time",
                "gain_time", "ranking_time", "tree_time", "rankings", "best_gain", "best_score",
                "hull_vertices", "viewpoint_distance"]
RRG_DETERMINISTIC = ["graph_states", "graph_motions", "expansion_failures", "occupied_failures",
                     "unknown_failures", "beyond_window_failures", "rankings", "best_gain",
                     "best_score", "hull_vertices", "viewpoint_distance", "status"]
WALL = {"id", "time", "memory", "sim_speed", "scan_time", "tree_time", "gain_time",
        "shadow_gain_time"}


def columns(db, table):
    return [r[1] for r in db.execute("PRAGMA table_info(%s)" % table)]


def tables(db, path, expected):
    for table, cols in expected.items():
        have = columns(db, table)
        missing = [c for c in cols if c not in have]
        assert not missing, "%s: table %s lacks %s (has %s)" % (path, table, missing, have)
    # The fixed columns come first, in OMPL's order: Planner Arena reads them by position.
    assert columns(db, "experiments")[:12] == EXPECTED["experiments"], columns(db, "experiments")
    assert columns(db, "runs")[:3] == ["id", "experimentid", "plannerid"]
    assert columns(db, "progress")[:2] == ["runid", "time"]
    enums = db.execute("SELECT value, description FROM enums WHERE name='status' "
                       "ORDER BY value").fetchall()
    assert len(enums) == 9 and enums[6][1] == "Exact solution" and enums[4][1] == "Timeout", enums
    names = [r[0] for r in db.execute("SELECT name FROM plannerConfigs")]
    assert all(not " " in x for x in names), names
    versions = {r[0] for r in db.execute("SELECT version FROM experiments")}
    assert all(v.startswith("OMPL graphgain-") for v in versions), versions


def schema(path, runs, statuses):
    db = sqlite3.connect(path)
    tables(db, path, EXPECTED)
    n = db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    assert n == runs, "%s: %d runs, expected %d" % (path, n, runs)
    if statuses:
        got = [r[0] for r in db.execute("SELECT status FROM runs ORDER BY id")]
        assert got == statuses, "%s: statuses %s, expected %s" % (path, got, statuses)
    print("%s: schema ok, %d runs" % (path, n))


def runtime(path, problems, runs, planners):
    db = sqlite3.connect(path)
    expected = dict(EXPECTED)
    expected["runs"] = RUNTIME_RUNS
    expected["progress"] = ["runid", "time", "graph_states", "expansion_failures"]
    expected["experiments"] = EXPECTED["experiments"] + ["world", "method", "iteration",
                                                         "window_half_x", "map_resolution",
                                                         "robot_radius"]
    tables(db, path, expected)
    exps = [r[0] for r in db.execute("SELECT name FROM experiments")]
    assert len(exps) == problems, "%s: experiments %s, expected %d" % (path, exps, problems)
    assert all(" " not in e for e in exps), exps
    for e in exps:
        for p in planners:
            n = db.execute("SELECT COUNT(*) FROM runs r JOIN experiments e ON r.experimentid=e.id "
                           "JOIN plannerConfigs p ON r.plannerid=p.id WHERE e.name=? AND "
                           "p.name=?", (e, "geometric_" + p)).fetchone()[0]
            assert n == runs, "%s: %s has %d runs of %s, expected %d" % (path, e, n, p, runs)
    for p in [p for p in planners if p.startswith("ExplorationRRG")]:
        bad = db.execute("SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid=p.id "
                         "WHERE p.name=? AND (r.graph_states < 2 OR r.rankings < 1 OR "
                         "r.gain_time IS NULL OR r.status NOT IN (5, 6))",
                         ("geometric_" + p,)).fetchone()[0]
        assert bad == 0, "%s: %d runs of %s without a ranked graph" % (path, bad, p)
    hull = db.execute("SELECT MIN(r.hull_time) FROM runs r JOIN plannerConfigs p ON "
                      "r.plannerid=p.id WHERE p.name='geometric_ExplorationRRG_GraphGain'"
                      ).fetchone()[0]
    if "ExplorationRRG_GraphGain" in planners:
        assert hull is not None and hull > 0, "%s: Graph Gain runs without hull time" % path
    prog = db.execute("SELECT COUNT(*) FROM progress").fetchone()[0]
    assert prog > 0, "%s: no progress rows" % path
    print("%s: runtime schema ok, %d problems x %d planners x %d runs" % (
        path, problems, len(planners), runs))


def rrg_rows(path):
    db = sqlite3.connect(path)
    q = ("SELECT e.name, p.name, %s FROM runs r JOIN experiments e ON r.experimentid=e.id "
         "JOIN plannerConfigs p ON r.plannerid=p.id WHERE p.name LIKE 'geometric_ExplorationRRG%%' "
         "ORDER BY e.name, p.name, r.id" % ",".join("r." + c for c in RRG_DETERMINISTIC))
    return db.execute(q).fetchall()


def same_rrg(a, b):
    ra, rb = rrg_rows(a), rrg_rows(b)
    assert ra and ra == rb, "ExplorationRRG runs differ:\n%s\n%s" % (ra, rb)
    print("%s and %s: the same %d ExplorationRRG runs" % (a, b, len(ra)))


def rows(path):
    db = sqlite3.connect(path)
    cols = [c for c in columns(db, "runs") if c not in WALL and c not in ("experimentid",
                                                                          "plannerid")]
    q = ("SELECT e.name, p.name, %s, r.id FROM runs r JOIN experiments e ON r.experimentid=e.id "
         "JOIN plannerConfigs p ON r.plannerid=p.id" % ",".join("r." + c for c in cols))
    out = {}
    for r in db.execute(q):
        prog = db.execute("SELECT time, observed_coverage, explored_volume, distance FROM progress "
                          "WHERE runid=? ORDER BY time", (r[-1],)).fetchall()
        out[(r[0], r[1], r[cols.index("seed") + 2])] = (dict(zip(cols, r[2:-1])), prog)
    return out


def same(a, b):
    ra, rb = rows(a), rows(b)
    assert ra.keys() == rb.keys(), "runs differ: %s vs %s" % (sorted(ra), sorted(rb))
    for k in ra:
        assert ra[k] == rb[k], "run %s differs:\n%s\n%s" % (k, ra[k], rb[k])
    print("%s and %s hold the same %d runs" % (a, b, len(ra)))


if __name__ == "__main__":
    try:
        if sys.argv[1] == "schema":
            schema(sys.argv[2], int(sys.argv[3]), [int(s) for s in sys.argv[4:]])
        elif sys.argv[1] == "same":
            same(sys.argv[2], sys.argv[3])
        elif sys.argv[1] == "runtime":
            runtime(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:])
        elif sys.argv[1] == "same_rrg":
            same_rrg(sys.argv[2], sys.argv[3])
        else:
            raise SystemExit(__doc__)
    except AssertionError as e:
        print("FAIL:", e, file=sys.stderr)
        sys.exit(1)
