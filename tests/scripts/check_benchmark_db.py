#!/usr/bin/python3
"""Checks a benchmark database made by ompl_benchmark_statistics from graphgain's logs.

  check_benchmark_db.py schema DB RUNS [STATUS...]   Planner Arena's tables and columns, RUNS
                                                       rows, and (optionally) these status values
                                                       in run order.
  check_benchmark_db.py runs DB RUNS [STATUS...]     The same with only the run columns every run
                                                       has (a run killed before its metrics.json has
                                                       none of the others).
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
  check_benchmark_db.py values DB [ROOT...]          Every exploration run's values: coverages in
                                                     [0, 1], t95 <= t99 <= sim time, graph reach
                                                     present, status as the run's metrics.json
                                                     says, and every column copied from it (those
                                                     docs/metrics.schema.json's x-db names) equal
                                                     to it (read from ROOT/runs/<experiment>/
                                                     <method>_s<seed>; ROOT defaults to DB's
                                                     folder), progress in range and ending at the
                                                     run's final state.
  check_benchmark_db.py report DB SUMMARY_MD         scripts/report's means +- std, Graph/Unknown
                                                     ratios and runs by status, recomputed from DB
                                                     in SQL, match SUMMARY_MD to its printed
                                                     precision.
"""
import json
import math
import os
import re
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


# The run columns of a run without metrics.json: the runner's record and the campaign's seed.
RECORD_RUNS = ["id", "experimentid", "plannerid", "status", "time", "memory", "solved", "seed"]


def schema(path, runs, statuses, expected=EXPECTED):
    db = sqlite3.connect(path)
    tables(db, path, expected)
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


# ompl_benchmark_statistics' status values (its enums table) for an exploration run.
EXACT, APPROXIMATE, TIMEOUT, CRASH = 6, 5, 4, 7
EXPLORED_OUT = ("no_candidates", "returned_home")  # the ends that count as the exact solution
SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs",
                      "metrics.schema.json")


def copied_columns():
    """The run columns the database copies from metrics.json, as docs/metrics.schema.json's
    'x-db' says: {column: (type, path of keys in metrics.json, field or None)}."""
    out = {}

    def walk(props, path):
        for key, p in props.items():
            if "x-db" in p:
                name, kind = p["x-db"]["column"].split()
                out[name] = (kind, path + [key], p["x-db"].get("field"))
            walk(p.get("properties", {}), path + [key])
    walk(json.load(open(SCHEMA))["properties"], [])
    assert "graph_reach" in out and "observed_coverage" in out, "%s: %s" % (SCHEMA, sorted(out))
    return out


def metric(m, path, field):
    for key in path:
        m = m.get(key) if isinstance(m, dict) else None
    if field is not None:
        m = m.get(field) if isinstance(m, dict) else None
    return m


def as_logged(v):
    """A metrics.json number as the log carries it (bench::formatReal, %.10g) and the database
    reads it back: the exact value the database must hold."""
    if v is None:
        return None
    if isinstance(v, str):
        return v
    if isinstance(v, bool) or isinstance(v, int):
        return int(v)
    return float("%.10g" % v)


def run_dir(roots, experiment, planner, seed):
    method = {"geometric_GraphGain": "graph", "geometric_UnknownGain": "unknown"}[planner]
    for root in roots:
        d = os.path.join(root, "runs", experiment, "%s_s%d" % (method, seed))
        if os.path.isdir(d):
            return d
    return None


def values(path, roots):
    db = sqlite3.connect(path)
    db.row_factory = sqlite3.Row
    q = ("SELECT e.name AS experiment, p.name AS planner, r.* FROM runs r JOIN experiments e ON "
         "r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY r.id")
    # A column no run's log carried is absent (NULL): a campaign whose every run was killed
    # before its metrics.json has none of metrics.json's columns.
    runs = [dict(r) for r in db.execute(q).fetchall()]
    for r in runs:
        for c in ("sim_time", "time_to_95", "time_to_99", "observed_coverage", "floor_coverage",
                  "graph_reach", "termination_reason", "completed"):
            r.setdefault(c, None)
    assert runs, "%s: no runs" % path
    copied = copied_columns()
    for r in runs:
        name = "%s: run %d (%s, %s, seed %s)" % (path, r["id"], r["experiment"], r["planner"],
                                                r["seed"])
        for c in ("observed_coverage", "floor_coverage", "graph_reach"):
            v = r[c]
            assert v is None or 0.0 <= v <= 1.0, "%s: %s %r outside [0, 1]" % (name, c, v)
        t95, t99, sim = r["time_to_95"], r["time_to_99"], r["sim_time"]
        if t99 is not None:
            assert sim is not None and 0.0 <= t99 <= sim, "%s: t99 %r beyond sim time %r" % (
                name, t99, sim)
            assert t95 is not None and t95 <= t99, "%s: t95 %r, t99 %r" % (name, t95, t99)
        if t95 is not None:
            assert sim is not None and 0.0 <= t95 <= sim, "%s: t95 %r beyond sim time %r" % (
                name, t95, sim)
        obs = r["observed_coverage"]
        # Every coverage sample sets the first time it reaches 95 % and 99 %, and the final
        # coverage is a sample.
        if obs is not None and obs >= 0.99 + 1e-9:
            assert t99 is not None, "%s: observed coverage %r without t99" % (name, obs)
        if obs is not None and obs >= 0.95 + 1e-9:
            assert t95 is not None, "%s: observed coverage %r without t95" % (name, obs)
        assert r["solved"] == (1 if r["status"] == EXACT else 0), "%s: solved %r with status %r" % (
            name, r["solved"], r["status"])
        d = run_dir(roots, r["experiment"], r["planner"], r["seed"])
        assert d is not None, "%s: no run folder under %s" % (name, roots)
        mp = os.path.join(d, "metrics.json")
        if r["status"] in (EXACT, APPROXIMATE):
            assert os.path.isfile(mp), "%s: status %d without %s" % (name, r["status"], mp)
            assert r["graph_reach"] is not None, "%s: no graph reach" % name
        if not os.path.isfile(mp):
            # A crash or a timeout before metrics.json: nothing of the run's values was copied.
            assert r["status"] in (TIMEOUT, CRASH), "%s: status %r without metrics.json" % (
                name, r["status"])
            for c in copied:
                assert r.get(c) is None, "%s: %s %r without metrics.json" % (name, c, r.get(c))
            continue
        m = json.load(open(mp))
        if r["status"] in (EXACT, APPROXIMATE):
            assert m["completed"] is True, "%s: status %d, metrics not completed" % (
                name, r["status"])
            want = EXACT if m["termination_reason"] in EXPLORED_OUT else APPROXIMATE
            assert r["status"] == want, "%s: status %d, but metrics.json ended as %s" % (
                name, r["status"], m["termination_reason"])
        # Every value the database copies (the wall-clock ones too: the same metrics.json).
        for c, (_, keys, field) in copied.items():
            v = metric(m, keys, field)
            want = as_logged(v)
            key = ".".join(keys + ([field] if field else []))
            assert r.get(c) == want, "%s: %s %r, metrics.json %s %r" % (name, c, r.get(c), key,
                                                                         v)
        prog = db.execute("SELECT time, observed_coverage FROM progress WHERE runid = ? "
                          "ORDER BY time", (r["id"],)).fetchall()
        assert prog, "%s: no progress" % name
        for t, o in prog:
            assert 0.0 <= t <= sim + 0.005, "%s: progress at %r beyond sim time %r" % (name, t, sim)
            assert o is not None and 0.0 <= o <= 1.0, "%s: progress coverage %r at %r" % (
                name, o, t)
        # The last sample is the run's final state (coverage.csv: 2 decimals of time, 6 of
        # coverage).
        t, o = prog[-1]
        assert abs(t - sim) <= 0.005 + 1e-9, "%s: progress ends at %r, sim time %r" % (name, t, sim)
        assert abs(o - obs) <= 5e-7 + 1e-12, "%s: progress ends at coverage %r, final %r" % (
            name, o, obs)
    print("%s: values ok, %d runs" % (path, len(runs)))


# The report's Graph/Unknown ratio columns after the gain time on the same trees (run columns,
# ratios of the means over runs).
RATIO_KEYS = ["observed_coverage", "graph_reach", "time_to_95", "time_to_99", "reach_time_to_99",
              "sim_time", "distance"]


def recomputed_ratios(db):
    """Per world, what scripts/report's Graph/Unknown table must show, computed in SQL: the
    ratios of the means over runs, and the mean over runs of each run's gain time on the same
    trees (Graph Gain's over Unknown Gain's, from the run's own and its shadow gain time)."""
    out = {}
    worlds = [w for (w,) in db.execute("SELECT name FROM experiments ORDER BY id")]
    for w in worlds:
        row = {}
        for c in RATIO_KEYS:
            a, b = (db.execute("SELECT AVG(r.%s) FROM runs r JOIN experiments e ON "
                               "r.experimentid = e.id JOIN plannerConfigs p ON r.plannerid = p.id "
                               "WHERE e.name = ? AND p.name = ?" % c,
                               (w, "geometric_" + m)).fetchone()[0]
                    for m in ("GraphGain", "UnknownGain"))
            row[c] = (a / b, 3) if a is not None and b else None
        same = db.execute(
            "SELECT 100.0 * AVG(CASE p.name WHEN 'geometric_GraphGain' THEN "
            "r.gain_time / r.shadow_gain_time ELSE r.shadow_gain_time / r.gain_time END) "
            "FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON "
            "r.plannerid = p.id WHERE e.name = ? AND r.gain_time <> 0 AND "
            "r.shadow_gain_time <> 0 AND p.name IN ('geometric_GraphGain', "
            "'geometric_UnknownGain')", (w,)).fetchone()[0]
        row["same_trees"] = (same, 1) if same is not None else None
        out[w] = row
    return out


def table(text, heading):
    """The rows (lists of cells) of the first table after the line `heading` in markdown."""
    lines = text.splitlines()
    assert heading in lines, "no section %r" % heading
    rows = []
    for line in lines[lines.index(heading) + 1:]:
        if line.startswith("|"):
            rows.append([c.strip() for c in line.strip().strip("|").split("|")])
        elif rows:
            break
    assert len(rows) >= 2, "section %r has no table" % heading
    return rows[2:]  # past the header and the |---| line


def printed_matches(cell, want, what):
    if want is None:
        assert cell == "–", "%s: report prints %r, the database gives none" % (what, cell)
        return
    value, digits = want
    m = re.fullmatch(r"(-?\d+(?:\.\d+)?)( %)?", cell)
    assert m, "%s: report prints %r, the database gives %.6f" % (what, cell, value)
    assert len(m.group(1).split(".")[1] if "." in m.group(1) else "") == digits, (
        "%s: %r is not printed to %d decimals" % (what, cell, digits))
    # To the printed precision: the printed number is the value rounded (half a unit of its last
    # digit, and a little for the two sums' different rounding).
    assert abs(float(m.group(1)) - value) <= 0.5 * 10 ** -digits + 1e-9, (
        "%s: report prints %s, the database gives %.6f" % (what, cell, value))


# The report's first table: run column, scale, decimals, per column after world, method, runs.
SUMMARY_COLUMNS = [("observed_coverage", 100, 2), ("graph_reach", 100, 2), ("sim_time", 1, 1),
                   ("time_to_95", 1, 1), ("time_to_99", 1, 1), ("reach_time_to_99", 1, 1),
                   ("distance", 1, 1), ("collisions", 1, 1), ("gain_time", 1, 2)]


def mean_std_sql(db, column, world, planner):
    """(mean, sample std) of a run column over one world's runs of one planner, in SQL (two
    passes); None without values; the std of a single value is 0."""
    where = ("FROM runs r JOIN experiments e ON r.experimentid = e.id JOIN plannerConfigs p ON "
             "r.plannerid = p.id WHERE e.name = ? AND p.name = ? AND r.%s IS NOT NULL" % column)
    n, mean = db.execute("SELECT COUNT(r.%s), AVG(r.%s) %s" % (column, column, where),
                         (world, planner)).fetchone()
    if not n:
        return None
    ss = db.execute("SELECT SUM((r.%s - ?) * (r.%s - ?)) %s" % (column, column, where),
                    (mean, mean, world, planner)).fetchone()[0]
    return mean, (math.sqrt(ss / (n - 1)) if n > 1 else 0.0)


def report(path, summary_path):
    db = sqlite3.connect(path)
    text = open(summary_path).read()
    want = recomputed_ratios(db)
    rows = {r[0]: r for r in table(text, "## Graph Gain / Unknown Gain")}
    assert sorted(rows) == sorted(want), "%s: ratio rows for %s, database worlds %s" % (
        summary_path, sorted(rows), sorted(want))
    for w, v in want.items():
        cells = rows[w]
        for i, k in enumerate(["same_trees"] + RATIO_KEYS):
            printed_matches(cells[1 + i], v[k], "%s: %s %s ratio" % (summary_path, w, k))
    # Mean +- std over seeds per world and method: a row for each the database holds.
    pairs = sorted(db.execute("SELECT DISTINCT e.name, p.name FROM runs r JOIN experiments e ON "
                              "r.experimentid = e.id JOIN plannerConfigs p ON "
                              "r.plannerid = p.id").fetchall())
    main = table(text, "# Benchmark summary")
    printed = sorted((c[0], "geometric_" + c[1]) for c in main)
    assert printed == pairs, "%s: rows for %s, database %s" % (summary_path, printed, pairs)
    for cells in main:
        w, m = cells[0], cells[1]
        planner = "geometric_" + m
        n = db.execute("SELECT COUNT(*) FROM runs r JOIN experiments e ON r.experimentid = e.id "
                       "JOIN plannerConfigs p ON r.plannerid = p.id WHERE e.name = ? AND "
                       "p.name = ?", (w, planner)).fetchone()[0]
        assert cells[2] == str(n), "%s: %s %s: %s runs, database %d" % (summary_path, w, m,
                                                                       cells[2], n)
        for i, (c, scale, digits) in enumerate(SUMMARY_COLUMNS):
            what = "%s: %s %s %s mean" % (summary_path, w, m, c)
            ms = mean_std_sql(db, c, w, planner)
            if ms is None:
                assert cells[3 + i] == "–", "%s: report prints %r, the database gives none" % (
                    what, cells[3 + i])
                continue
            parts = cells[3 + i].split(" ± ")
            assert len(parts) == 2, "%s: report prints %r" % (what, cells[3 + i])
            printed_matches(parts[0], (ms[0] * scale, digits), what)
            printed_matches(parts[1], (ms[1] * scale, digits), what.replace(" mean", " std"))
    # Runs by status: the count of each status per world and method.
    status_cols = [6, 5, 4, 7, 1]
    for cells in table(text, "## Runs by status"):
        w, m = cells[0], cells[1]
        for i, s in enumerate(status_cols):
            n = db.execute("SELECT COUNT(*) FROM runs r JOIN experiments e ON r.experimentid = "
                           "e.id JOIN plannerConfigs p ON r.plannerid = p.id WHERE e.name = ? "
                           "AND p.name = ? AND r.status = ?",
                           (w, "geometric_" + m, s)).fetchone()[0]
            assert cells[2 + i] == str(n), "%s: %s %s: %s runs of status %d, database %d" % (
                summary_path, w, m, cells[2 + i], s, n)
    print("%s: the report's means, ratios and status counts match %s" % (summary_path, path))


if __name__ == "__main__":
    try:
        if sys.argv[1] == "schema":
            schema(sys.argv[2], int(sys.argv[3]), [int(s) for s in sys.argv[4:]])
        elif sys.argv[1] == "runs":
            schema(sys.argv[2], int(sys.argv[3]), [int(s) for s in sys.argv[4:]],
                   dict(EXPECTED, runs=RECORD_RUNS, progress=["runid", "time"]))
        elif sys.argv[1] == "same":
            same(sys.argv[2], sys.argv[3])
        elif sys.argv[1] == "runtime":
            runtime(sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:])
        elif sys.argv[1] == "same_rrg":
            same_rrg(sys.argv[2], sys.argv[3])
        elif sys.argv[1] == "values":
            values(sys.argv[2], sys.argv[3:] or [os.path.dirname(os.path.abspath(sys.argv[2]))])
        elif sys.argv[1] == "report":
            report(sys.argv[2], sys.argv[3])
        else:
            raise SystemExit(__doc__)
    except AssertionError as e:
        print("FAIL:", e, file=sys.stderr)
        sys.exit(1)
