#!/usr/bin/python3
"""Compares two campaign databases (coverage.db) by content: a merged sharded campaign against
the same campaign run unsharded. Used by tests/scripts/test_slurm.sh and test_parallel_shards.sh.

  compare_coverage_db.py EXPECTED_DB ACTUAL_DB [RUNS]

Exit 0 when both hold the same content (and RUNS runs, if given), 1 naming the first difference.

Rows are matched by what they are, not by their ids (a merge may number them differently):
experiments by name, planner configurations by name, runs by (experiment, planner, seed),
progress rows by their run and in time order. Every table and column is compared, except the
values that legitimately differ between two executions of the same runs:
  - ids and foreign keys (experiments.id, plannerConfigs.id, runs.id, runs.experimentid,
    runs.plannerid, progress.runid): replaced by the names they point at;
  - experiments.totaltime: the sum of the runs' wall-clock times;
  - experiments.date, hostname, cpuinfo: when and where the logs were written (a cluster task
    runs on whichever node it gets);
  - runs.time (wall s), runs.memory (peak RSS MB), runs.sim_speed (simulated s per wall s),
    runs.scan_time, tree_time, gain_time, shadow_gain_time (per-iteration wall ms): wall-clock
    measurements.
Everything else (the runs' status, coverage, distance, simulated time, iterations, ...; the
progress samples, whose `time` is *simulated* time; the experiments' parameters and setup text;
the planners' settings; the enums) must be equal exactly: the runs are deterministic for a seed,
and the logs print every value the same way. A new column is compared unless it is added here.
"""
import sqlite3
import sys

EXCLUDED = {
    "experiments": {"id", "totaltime", "date", "hostname", "cpuinfo"},
    "plannerConfigs": {"id"},
    "runs": {"id", "experimentid", "plannerid", "time", "memory", "sim_speed", "scan_time",
             "tree_time", "gain_time", "shadow_gain_time"},
    "progress": {"runid"},
    "enums": set(),
}


class Different(Exception):
    pass


def columns(db, table):
    return [r[1] for r in db.execute("PRAGMA table_info(%s)" % table)]


def select(db, table, cols, order=""):
    return db.execute("SELECT %s FROM %s %s" % (",".join('"%s"' % c for c in cols), table,
                                                 order)).fetchall()


def content(path):
    """The database's content as plain values keyed by names, without the excluded columns."""
    db = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
    tables = sorted(r[0] for r in db.execute(
        "SELECT name FROM sqlite_master WHERE type='table' AND name NOT LIKE 'sqlite_%'"))
    out = {"tables": tables, "columns": {t: columns(db, t) for t in tables}}
    missing = [t for t in EXCLUDED if t not in tables]
    if missing:
        raise Different("%s: no table %s (has %s)" % (path, missing, tables))

    def kept(table):
        return [c for c in columns(db, table) if c not in EXCLUDED[table]]

    def keyed(what, pairs):
        d = {}
        for k, v in pairs:
            if k in d:
                raise Different("%s: two %s %s" % (path, what, k))
            d[k] = v
        return d

    exp_name = dict(db.execute("SELECT id, name FROM experiments"))
    planner_name = dict(db.execute("SELECT id, name FROM plannerConfigs"))
    cols = kept("experiments")
    out["experiments"] = keyed("experiments named", (
        (r[cols.index("name")], dict(zip(cols, r))) for r in select(db, "experiments", cols)))
    cols = kept("plannerConfigs")
    out["plannerConfigs"] = keyed("planners named", (
        (r[cols.index("name")], dict(zip(cols, r))) for r in select(db, "plannerConfigs", cols)))
    cols = kept("enums")
    out["enums"] = sorted(select(db, "enums", cols))

    run_cols = kept("runs")
    prog_cols = kept("progress")
    runs = []
    for r in select(db, "runs", ["id", "experimentid", "plannerid"] + run_cols):
        rid, eid, pid, values = r[0], r[1], r[2], dict(zip(run_cols, r[3:]))
        if eid not in exp_name or pid not in planner_name:
            raise Different("%s: run %d points at experiment %s / planner %s, which do not exist"
                            % (path, rid, eid, pid))
        progress = select(db, "progress WHERE runid=%d" % rid, prog_cols, "ORDER BY time")
        runs.append(((exp_name[eid], planner_name[pid], values.get("seed")),
                     (values, progress)))
    out["runs"] = keyed("runs", runs)
    orphans = db.execute("SELECT COUNT(*) FROM progress WHERE runid NOT IN "
                         "(SELECT id FROM runs)").fetchone()[0]
    if orphans:
        raise Different("%s: %d progress rows of no run" % (path, orphans))
    out["progress_columns"] = prog_cols
    return out


def differences(a, b, label):
    """The first difference between two dicts of rows, as a message (None when equal)."""
    if a.keys() != b.keys():
        return "%s differ: only expected %s, only actual %s" % (
            label, sorted(set(a) - set(b)), sorted(set(b) - set(a)))
    for k in sorted(a):
        if a[k] != b[k]:
            return "%s %s differs:\n  expected %s\n  actual   %s" % (label, k, a[k], b[k])
    return None


def compare(expected_path, actual_path, runs=None):
    e, a = content(expected_path), content(actual_path)
    if e["tables"] != a["tables"]:
        raise Different("tables differ: %s vs %s" % (e["tables"], a["tables"]))
    for t in e["tables"]:
        if e["columns"][t] != a["columns"][t]:
            raise Different("columns of %s differ:\n  expected %s\n  actual   %s"
                            % (t, e["columns"][t], a["columns"][t]))
    for what in ("experiments", "plannerConfigs"):
        d = differences(e[what], a[what], what)
        if d:
            raise Different(d)
    if e["enums"] != a["enums"]:
        raise Different("enums differ:\n  expected %s\n  actual   %s" % (e["enums"], a["enums"]))
    if not e["runs"]:
        raise Different("%s: no runs" % expected_path)
    if runs is not None and len(e["runs"]) != runs:
        raise Different("%s: %d runs, expected %d" % (expected_path, len(e["runs"]), runs))
    if e["runs"].keys() != a["runs"].keys():
        raise Different("runs (experiment, planner, seed) differ: only expected %s, only "
                        "actual %s" % (sorted(set(e["runs"]) - set(a["runs"])),
                                       sorted(set(a["runs"]) - set(e["runs"]))))
    for k in sorted(e["runs"]):
        (ev, ep), (av, ap) = e["runs"][k], a["runs"][k]
        d = differences(ev, av, "run %s: column" % (k,))
        if d:
            raise Different(d)
        if not ep:
            raise Different("run %s: no progress rows" % (k,))
        if ep != ap:
            raise Different("run %s: progress rows %s differ:\n  expected %s\n  actual   %s"
                            % (k, e["progress_columns"], ep, ap))
    samples = sum(len(p) for _, p in e["runs"].values())
    print("%s and %s hold the same %d experiments, %d planners, %d runs and %d progress rows "
          "(wall-clock, host and date columns excluded)" % (
              expected_path, actual_path, len(e["experiments"]), len(e["plannerConfigs"]),
              len(e["runs"]), samples))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        raise SystemExit(__doc__)
    try:
        compare(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else None)
    except (Different, sqlite3.Error) as err:
        print("FAIL: compare_coverage_db: %s" % err, file=sys.stderr)
        sys.exit(1)
