#!/usr/bin/env python3
"""Load trials from an oacbench results database into pandas and plot a metric over git revisions.

    /usr/bin/python3 tools/results_pandas.py DB [--scenario KEY] [--metric NAME] [--out plot.png]

DB is a results.sqlite (docs/results-db.md). Without --scenario/--metric it
lists what the database holds. The plot shows, per git revision in the order
the revisions were first run, the metric's mean over all trials of that
scenario with its standard error. Needs python3-pandas and python3-matplotlib.
"""
from __future__ import annotations

import argparse
import sqlite3
import sys


def load_trials(db: str):
    """One row per trial and metric, with the run's revision, seed and time."""
    import pandas as pd

    with sqlite3.connect(db) as connection:
        return pd.read_sql_query(
            "SELECT run_id, command, scenario_key, experiment, strategy, run_seed, git_revision, started_at, "
            "machine, trial, status, metric, value FROM trial_metrics",
            connection, parse_dates=["started_at"])


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("db")
    parser.add_argument("--scenario", help="scenario key (runs.scenario_key), e.g. settle-foam_10_random")
    parser.add_argument("--metric", help="metric name, e.g. time_to_rest_s")
    parser.add_argument("--out", default="metric_over_revisions.png")
    args = parser.parse_args(argv)
    try:
        trials = load_trials(args.db)
    except ImportError:
        print("needs pandas (Debian: python3-pandas)", file=sys.stderr)
        return 2
    if not args.scenario or not args.metric:
        print(trials.groupby(["scenario_key", "metric"]).size().rename("values").to_string())
        return 0
    rows = trials[(trials.scenario_key == args.scenario) & (trials.metric == args.metric)].copy()
    if rows.empty:
        print(f"no values of {args.metric} for {args.scenario}", file=sys.stderr)
        return 1
    rows["git_revision"] = rows["git_revision"].fillna("unknown").str[:10]
    per_revision = (rows.groupby("git_revision")
                    .agg(first_run=("started_at", "min"), mean=("value", "mean"), std=("value", "std"),
                         n=("value", "size"))
                    .sort_values("first_run"))
    per_revision["sem"] = (per_revision["std"] / per_revision["n"] ** 0.5).fillna(0.0)
    print(per_revision.to_string())

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(7, 3.5))
    axes.errorbar(range(len(per_revision)), per_revision["mean"], yerr=per_revision["sem"], marker="o", capsize=3)
    axes.set_xticks(range(len(per_revision)))
    axes.set_xticklabels(per_revision.index, rotation=30, ha="right", fontsize=8)
    axes.set_xlabel("git revision (in the order first run)")
    axes.set_ylabel(args.metric)
    axes.set_title(f"{args.scenario}: {args.metric} (mean ± s.e.)", fontsize=10)
    axes.grid(alpha=0.3)
    figure.savefig(args.out, bbox_inches="tight")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
