#!/usr/bin/env python3
"""Which quick-suite metrics moved between two baselines, by experiment.

    tools/engine_moves.py OLD.json NEW.json [--top N]

Reads two files written by `oacbench baseline save` and prints, for each
experiment, how many metric means are equal to the bit, how many moved
within the old baseline's noise (|new - old| <= 2 std, std > 0), and how
many moved beyond it, with the largest moves. docs/engine.md's table of what
the engine change moved was made with it.
"""
import json
import math
import sys
from collections import defaultdict


def main(argv):
    if len(argv) < 3:
        print(__doc__)
        return 2
    top = int(argv[argv.index("--top") + 1]) if "--top" in argv else 3
    old = json.load(open(argv[1]))["scenarios"]
    new = json.load(open(argv[2]))["scenarios"]
    rows = defaultdict(lambda: {"equal": 0, "noise": 0, "beyond": 0, "gone": 0, "moves": []})
    for name, sc in old.items():
        r = rows[sc["experiment"]]
        if name not in new:
            r["gone"] += len(sc["metrics"])
            continue
        for metric, v in sc["metrics"].items():
            if metric.startswith("wall_") or metric not in new[name]["metrics"]:
                r["gone"] += metric not in new[name]["metrics"]
                continue
            a, b, sd = v["mean"], new[name]["metrics"][metric]["mean"], v.get("std") or 0.0
            if a == b or (isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b)):
                r["equal"] += 1
            elif a is None or b is None:
                # A metric with no value on one side (no attempt of that kind):
                # counted, but not ranked among the moves.
                r["beyond"] += 1
                r["moves"].append((-1.0, name, metric, a, b))
            elif sd > 0 and abs(b - a) <= 2 * sd:
                r["noise"] += 1
            else:
                r["beyond"] += 1
                scale = max(abs(a), 1e-9)
                r["moves"].append((abs(b - a) / scale, name, metric, a, b))
    print("| experiment | equal | within 2 std | beyond | largest moves (old -> new) |")
    print("|---|---|---|---|---|")
    for exp in sorted(rows):
        r = rows[exp]
        moves = sorted(r["moves"], reverse=True)[:top]
        text = "; ".join(f"{n.split('-', 1)[-1]} {m} {a:.4g} -> {b:.4g}" if a is not None and b is not None
                         else f"{n.split('-', 1)[-1]} {m} {a} -> {b}" for _, n, m, a, b in moves)
        print(f"| {exp} | {r['equal']} | {r['noise']} | {r['beyond']} | {text} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
