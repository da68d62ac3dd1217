#!/usr/bin/env python3
"""Markdown tables of oacbench results beside the source's numbers, for docs/results.md.

    tools/results_tables.py random_grasp DIR1 DIR2 ... (run folders of complex scenes 1-5, in order)
"""
import json
import sys
from pathlib import Path

# Thesis [F] Tables 7.17-7.21, the "random" column (30 attempts per scene).
THESIS_RANDOM = {
    "successful": [0, 0, 0, 0, 0],
    "unstable": [0, 1, 0, 1, 0],
    "collisions": [3, 4, 4, 6, 4],
    "unsuccessful": [27, 26, 26, 23, 26],
}


def trial_metrics(run_dir):
    lines = Path(run_dir, "trials.jsonl").read_text().splitlines()
    return [json.loads(l)["metrics"] for l in lines if l.strip()]


def random_grasp(dirs):
    rows = ["attempts", "successful", "unstable", "collisions", "unsuccessful"]
    extra = ["unreachable", "in_collision", "no_path", "hypotheses_processed", "detector_force_margin_n"]
    head = "| | " + " | ".join(f"scene {i + 1} sim | thesis" for i in range(len(dirs))) + " |"
    out = [head, "|---|" + "---|---|" * len(dirs)]
    metrics = [trial_metrics(d)[0] for d in dirs]
    for r in rows:
        cells = []
        for i, m in enumerate(metrics):
            thesis = 30 if r == "attempts" else THESIS_RANDOM[r][i]
            cells.append(f"{m.get(r, float('nan')):.0f} | {thesis}")
        out.append(f"| {r} | " + " | ".join(cells) + " |")
    for r in extra:
        cells = [f"{m.get(r, float('nan')):.4g} | –" for m in metrics]
        out.append(f"| {r} | " + " | ".join(cells) + " |")
    return "\n".join(out)


if __name__ == "__main__":
    if len(sys.argv) < 3 or sys.argv[1] != "random_grasp":
        sys.exit(__doc__)
    print(random_grasp(sys.argv[2:]))
