#!/usr/bin/env python3
"""Markdown tables of oacbench results beside the source's numbers, for docs/results.md.

    tools/results_tables.py random_grasp DIR1 DIR2 ... (run folders of complex scenes 1-5, in order)
    tools/results_tables.py reflex DIR1 DIR2 ...       (grasp_reflex runs of complex scenes 1-5, in order)
    tools/results_tables.py aarno DIR                  (DIR/<scene>_<combination> runs of scenarios/grasp_reflex/aarno)
    tools/results_tables.py thesis_objects DIR         (DIR/objectNN_<type> runs of scenarios/grasp_reflex/thesis_objects)
    tools/results_tables.py circles DIR                (a suite folder with circle_grasp-<group>-<name> runs and their
                                                        circle_grasp-reflex-<group>_<name> twins)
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


# Thesis [F] Tables 7.17-7.21, the "grasping reflex" column.
THESIS_REFLEX = {
    "successful": [6, 2, 4, 5, 2],
    "unstable": [5, 5, 2, 3, 14],
    "collisions": [18, 13, 12, 16, 9],
    "unsuccessful": [1, 10, 12, 6, 5],
}

# [A] Table 1: (successful, tested) per scene and column; Table 2: counts.
AARNO_SCENES = ["plate", "cup", "cup_knife", "three_objects"]
AARNO_COMBOS = ["gr", "pl_gr", "col_gr", "gr_pl_col"]
# (printed percentage, successful, tested): [A] prints 9% for 9/53 (17%); kept as printed.
AARNO_TABLE1 = {
    "plate": [(90, 9, 10), (67, 4, 6), (86, 6, 7), (80, 4, 5)],
    "cup": [(21, 14, 66), (27, 10, 37), (27, 13, 49), (29, 7, 24)],
    "cup_knife": [(20, 9, 45), (9, 3, 32), (26, 9, 35), (15, 3, 20)],
    "three_objects": [(6, 27, 434), (7, 7, 98), (9, 12, 139), (9, 9, 53)],
}
AARNO_COUNT_METRICS = ["aarno_count_no_grouping", "aarno_count_pl", "aarno_count_col", "aarno_count_pl_col",
                       "aarno_count_gr", "aarno_count_gr_pl", "aarno_count_gr_col", "aarno_count_gr_pl_col"]
AARNO_TABLE2 = {
    "plate": [46224, 35608, 38512, 30224, 80, 48, 56, 40],
    "cup": [172224, 96112, 89392, 56120, 528, 296, 392, 192],
    "cup_knife": [269360, 140920, 139136, 79104, 360, 256, 280, 160],
    "three_objects": [927368, 303960, 315336, 166008, 3472, 784, 1112, 424],
}

# Thesis Tables 7.4-7.16 (objects 2-14), summed over each object's experiments:
# (experiments, attempts, successful, unstable, collisions, unsuccessful).
# Object 1 (Tables 7.1-7.3) reports hypothesis counts only; its text: the first
# attempt succeeded in experiments 1 and 2.
THESIS_OBJECTS = {
    2: (4, 18, 2, 0, 13, 3), 3: (4, 13, 2, 1, 5, 5), 4: (2, 1, 1, 0, 0, 0), 5: (3, 10, 3, 0, 5, 2),
    6: (3, 1, 0, 0, 1, 0), 7: (4, 4, 0, 0, 2, 2), 8: (4, 16, 2, 4, 6, 4), 9: (2, 16, 0, 0, 11, 5),
    10: (3, 6, 2, 0, 1, 3), 11: (1, 1, 0, 1, 0, 0), 12: (3, 6, 1, 2, 0, 3), 13: (4, 10, 2, 0, 5, 3),
    14: (3, 17, 1, 2, 14, 0),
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


def reflex(dirs):
    rows = ["attempts", "successful", "unstable", "collisions", "unsuccessful"]
    extra = ["unreachable", "in_collision", "no_path", "hypotheses_generated", "cycles", "primitives_3d", "contours"]
    head = "| | " + " | ".join(f"scene {i + 1} sim | thesis" for i in range(len(dirs))) + " | total sim | thesis |"
    out = [head, "|---|" + "---|---|" * (len(dirs) + 1)]
    metrics = [trial_metrics(d)[0] for d in dirs]
    for r in rows:
        thesis = [30] * len(dirs) if r == "attempts" else THESIS_REFLEX[r][: len(dirs)]
        cells = [f"{m.get(r, float('nan')):.0f} | {t}" for m, t in zip(metrics, thesis)]
        cells.append(f"{sum(m.get(r, 0) for m in metrics):.0f} | {sum(thesis)}")
        out.append(f"| {r} | " + " | ".join(cells) + " |")
    for r in extra:
        cells = [f"{m.get(r, float('nan')):.4g} | –" for m in metrics] + ["– | –"]
        out.append(f"| {r} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def aarno(root):
    out = ["[A] Table 1, success rate (successful/tested), sim | [A]:", "",
           "| scene | " + " | ".join(c.replace("_", "+") + " sim | [A]" for c in AARNO_COMBOS) + " |",
           "|---|" + "---|---|" * len(AARNO_COMBOS)]
    for scene in AARNO_SCENES:
        cells = []
        for combo, (pct, s, t) in zip(AARNO_COMBOS, AARNO_TABLE1[scene]):
            m = trial_metrics(Path(root, f"{scene}_{combo}"))[0]
            ok, tested = m.get("successful", 0), m.get("attempts", 0)
            rate = f"{100 * ok / tested:.0f}% ({ok:.0f}/{tested:.0f})" if tested else "– (0/0)"
            cells.append(f"{rate} | {pct}% ({s}/{t})")
        out.append(f"| {scene} | " + " | ".join(cells) + " |")
    names = ["(no gr)", "+pl", "+col", "+pl+col", "gr", "gr+pl", "gr+col", "gr+pl+col"]
    out += ["", "[A] Table 2, hypotheses generated (first look), sim / [A]:", "",
            "| scene | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    for scene in AARNO_SCENES:
        m = trial_metrics(Path(root, f"{scene}_gr_pl_col"))[0]
        cells = [f"{m.get(k, float('nan')):.0f} / {a}" for k, a in zip(AARNO_COUNT_METRICS, AARNO_TABLE2[scene])]
        out.append(f"| {scene} | " + " | ".join(cells) + " |")
    return "\n".join(out)


def thesis_objects(root):
    rows = ["attempts", "successful", "unstable", "collisions", "unsuccessful"]
    out = ["| object | trials | " + " | ".join(f"{r} sim | thesis" for r in rows) +
           " | hypotheses (mean) | unreachable | in collision | no path |",
           "|---|---|" + "---|---|" * len(rows) + "---|---|---|---|"]
    for run in sorted(p for p in Path(root).glob("object*") if p.is_dir()):
        number = int(run.name[6:8])
        ms = trial_metrics(run)
        thesis = THESIS_OBJECTS.get(number)
        cells = []
        for k, r in enumerate(rows):
            sim = sum(m.get(r, 0) for m in ms)
            cells.append(f"{sim:.0f} | {thesis[k + 1] if thesis else '–'}")
        hyp = sum(m.get("hypotheses_generated", 0) for m in ms) / len(ms)
        extra = [f"{sum(m.get(k, 0) for m in ms):.0f}" for k in ("unreachable", "in_collision", "no_path")]
        exps = f"{len(ms)} ({thesis[0]})" if thesis else f"{len(ms)} (3)"
        out.append(f"| {number} {run.name[9:]} | {exps} | " + " | ".join(cells) + f" | {hyp:.0f} | " +
                   " | ".join(extra) + " |")
    return "\n".join(out)


def median(values):
    v = sorted(values)
    n = len(v)
    return float("nan") if n == 0 else (v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2)


def circles(root):
    """Per scene: detection (summed over trials) and brim grasps, beside the reflex on the same scene."""
    root = Path(root)
    out = ["| scene | trials | tilt ° | brims seen | found | false | dup. | centre mm | radius mm | normal ° "
           "| brim attempts | brim successes | reflex attempts | reflex successes |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    totals = {"seen": 0, "found": 0, "false": 0, "att": 0, "succ": 0, "ratt": 0, "rsucc": 0, "trials": 0}
    for run in sorted(root.glob("circle_grasp-*")):
        if run.name.startswith("circle_grasp-reflex-"):
            continue
        group_name = run.name[len("circle_grasp-"):]
        group, name = group_name.split("-", 1)
        ms = trial_metrics(run)
        twin = root / f"circle_grasp-reflex-{group}_{name}"
        rs = trial_metrics(twin) if twin.exists() else []
        seen = sum(m.get("true_brims", 0) for m in ms)
        found = sum(m.get("brims_detected", 0) for m in ms)
        false = sum(m.get("false_circles", 0) for m in ms)
        dup = sum(m.get("duplicate_circles", 0) for m in ms)
        att = sum(m.get("attempts", 0) for m in ms)
        succ = sum(m.get("successful", 0) for m in ms)
        ratt = sum(m.get("attempts", 0) for m in rs)
        rsucc = sum(m.get("successful", 0) for m in rs)
        err = lambda k: median([m[k] for m in ms if k in m])
        tilt = max(m.get("max_brim_tilt_deg", 0) for m in ms)
        out.append(f"| {group}/{name} | {len(ms)} | {tilt:.0f} | {seen:.0f} | {found:.0f} | {false:.0f} | {dup:.0f} | "
                   f"{err('center_error_mm'):.1f} | {err('radius_error_mm'):.1f} | {err('normal_error_deg'):.1f} | "
                   f"{att:.0f} | {succ:.0f} | {ratt:.0f} | {rsucc:.0f} |")
        for k, v in (("seen", seen), ("found", found), ("false", false), ("att", att), ("succ", succ),
                     ("ratt", ratt), ("rsucc", rsucc), ("trials", len(ms))):
            totals[k] += v
    t = totals
    out.append(f"| **all** | {t['trials']} | | {t['seen']:.0f} | {t['found']:.0f} | {t['false']:.0f} | | | | | "
               f"{t['att']:.0f} | {t['succ']:.0f} | {t['ratt']:.0f} | {t['rsucc']:.0f} |")
    return "\n".join(out)


if __name__ == "__main__":
    commands = {"random_grasp": lambda a: random_grasp(a), "reflex": lambda a: reflex(a),
                "aarno": lambda a: aarno(a[0]), "thesis_objects": lambda a: thesis_objects(a[0]),
                "circles": lambda a: circles(a[0])}
    if len(sys.argv) < 3 or sys.argv[1] not in commands:
        sys.exit(__doc__)
    print(commands[sys.argv[1]](sys.argv[2:]))
