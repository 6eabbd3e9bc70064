#!/usr/bin/python3
"""Checks a benchmark database made by ompl_benchmark_statistics from graphgain's logs.

  check_benchmark_db.py schema DB RUNS [STATUS...]   Planner Arena's tables and columns, RUNS
                                                       rows, and (optionally) these status values
                                                       in run order.
  check_benchmark_db.py same DB_A DB_B               The same runs (experiment, planner, every
                                                       column but the wall-clock ones) and the
                                                       same progress samples.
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
WALL = {"id", "time", "memory", "sim_speed", "scan_time", "tree_time", "gain_time",
        "shadow_gain_time"}


def columns(db, table):
    return [r[1] for r in db.execute("PRAGMA table_info(%s)" % table)]


def schema(path, runs, statuses):
    db = sqlite3.connect(path)
    for table, cols in EXPECTED.items():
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
    n = db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]
    assert n == runs, "%s: %d runs, expected %d" % (path, n, runs)
    if statuses:
        got = [r[0] for r in db.execute("SELECT status FROM runs ORDER BY id")]
        assert got == statuses, "%s: statuses %s, expected %s" % (path, got, statuses)
    names = [r[0] for r in db.execute("SELECT name FROM plannerConfigs")]
    assert all(not " " in x for x in names), names
    print("%s: schema ok, %d runs" % (path, n))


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
        else:
            raise SystemExit(__doc__)
    except AssertionError as e:
        print("FAIL:", e, file=sys.stderr)
        sys.exit(1)
