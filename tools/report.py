#!/usr/bin/env python3
"""Static HTML report of oacbench results.

    /usr/bin/python3 tools/report.py DIR [--embed] [--no-plots | --source-figures-only] [--max-images N]

DIR is either one run folder (`oacbench run --out DIR`: DIR/summary.json and
DIR/trials.jsonl) or a suite folder (`oacbench suite --out DIR`: one such run
folder per scenario, read one level deep, sorted by name); a compare folder
(`oacbench compare --out DIR`, with DIR/compare.json) gets a Compare section
with bar charts of the success rates first. The page is written
to DIR/report.html, the plots to DIR/report_files/*.png. The page loads
nothing from the network: plots and stereo images are relative links, or
embedded as base64 with --embed (one self-contained file to mail around).

Plots need matplotlib (Debian: python3-matplotlib, installed for
/usr/bin/python3). When the interpreter running this script lacks it (a pyenv
`python3` on PATH, say) the script re-runs itself under /usr/bin/python3 if
that one has it; otherwise it writes the page without plots and says so there.

Exit codes: 0 the page was written; 2 DIR does not exist or holds no results.
Standard library only, apart from the optional matplotlib.
"""
from __future__ import annotations

import argparse
import base64
import datetime
import html
import importlib.util
import json
import math
import os
import platform
import random
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import quote

EXIT_OK = 0
EXIT_NO_RESULTS = 2

REPORT_FILE = "report.html"
PLOT_FOLDER = "report_files"
SYSTEM_PYTHON = "/usr/bin/python3"
# Set when we re-run ourselves, so a broken system interpreter cannot loop.
NO_REEXEC_ENV = "OACBENCH_REPORT_NO_REEXEC"

# Expectation stats whose bounds are in the unit of the per-trial values and so
# can be drawn on the strip plot; a bound on `std` or `n` is not a level there.
STATS_DRAWN_ON_PLOT = ("mean", "min", "max")
MAX_TRIAL_ROWS = 1000
MAX_PROBLEM_ROWS = 50
DEFAULT_MAX_IMAGES = 24
IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg")


# ----------------------------------------------------------------------------
# Reading results


@dataclass
class TrialsFile:
    records: list[dict] = field(default_factory=list)
    unreadable_lines: list[int] = field(default_factory=list)  # 1-based, not the tail
    truncated_tail: bool = False  # the last line did not parse: a killed run
    present: bool = False


@dataclass
class Run:
    folder: Path
    name: str
    summary: dict
    summary_problem: str | None  # why summary.json could not be used, if so
    trials: TrialsFile
    anchor: str = ""
    strategy: str = ""  # the compare strategy that made this run, if any

    @property
    def has_summary(self) -> bool:
        return self.summary_problem is None

    @property
    def title(self) -> str:
        """The name the page shows: a compare run's scenario name alone is the same for every strategy."""
        return f"{self.name}, strategy {self.strategy}" if self.strategy else self.name


def is_run_folder(folder: Path) -> bool:
    return (folder / "summary.json").is_file() or (folder / "trials.jsonl").is_file()


def find_run_folders(root: Path) -> list[Path]:
    """The root itself when it is a run folder, else its run sub-folders."""
    if is_run_folder(root):
        return [root]
    children = [c for c in root.iterdir() if c.is_dir() and c.name != PLOT_FOLDER]
    return sorted((c for c in children if is_run_folder(c)), key=lambda c: c.name)


def read_summary(path: Path) -> tuple[dict, str | None]:
    if not path.is_file():
        return {}, "no summary.json (run not finished?)"
    try:
        data = json.loads(path.read_text(encoding="utf-8", errors="replace"))
    except (OSError, ValueError) as error:
        return {}, f"summary.json unreadable: {error}"
    if not isinstance(data, dict):
        return {}, "summary.json is not a JSON object"
    return data, None


def read_trials(path: Path) -> TrialsFile:
    result = TrialsFile()
    if not path.is_file():
        return result
    result.present = True
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return result
    numbered = [(i + 1, line) for i, line in enumerate(text.splitlines()) if line.strip()]
    for position, (line_number, line) in enumerate(numbered):
        try:
            record = json.loads(line)
        except ValueError:
            record = None
        if isinstance(record, dict):
            result.records.append(record)
        elif position == len(numbered) - 1:
            result.truncated_tail = True
        else:
            result.unreadable_lines.append(line_number)
    return result


def load_run(folder: Path) -> Run:
    summary, problem = read_summary(folder / "summary.json")
    trials = read_trials(folder / "trials.jsonl")
    name = summary.get("scenario") if isinstance(summary.get("scenario"), str) else None
    return Run(folder=folder, name=name or folder.name, summary=summary,
               summary_problem=problem, trials=trials)


# ----------------------------------------------------------------------------
# Deriving what the page shows (from summary.json first, trials.jsonl second)


def as_number(value) -> float | None:
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)) and math.isfinite(value):
        return float(value)
    return None


def trial_status(record: dict) -> str:
    status = record.get("status")
    return status if isinstance(status, str) and status else "unknown"


def status_counts(run: Run) -> dict[str, int]:
    counts: dict[str, int] = {}
    for record in run.trials.records:
        counts[trial_status(record)] = counts.get(trial_status(record), 0) + 1
    return counts


def trial_counts(run: Run) -> tuple[int | None, int, int, int]:
    """(planned, ok, sim_error, other) - the summary wins over the trial lines."""
    counts = status_counts(run)
    planned = run.summary.get("trials")
    planned = int(planned) if as_number(planned) is not None else None
    ok = run.summary.get("trials_ok")
    ok = int(ok) if as_number(ok) is not None else counts.get("ok", 0)
    sim_error = run.summary.get("trials_sim_error")
    sim_error = int(sim_error) if as_number(sim_error) is not None else counts.get("sim_error", 0)
    other = sum(n for status, n in counts.items() if status not in ("ok", "sim_error"))
    return planned, ok, sim_error, other


def per_trial_values(run: Run, metric: str) -> list[tuple[float, str]]:
    values = []
    for record in run.trials.records:
        metrics = record.get("metrics")
        if isinstance(metrics, dict):
            value = as_number(metrics.get(metric))
            if value is not None:
                values.append((value, trial_status(record)))
    return values


def metric_names(run: Run) -> list[str]:
    """Summary order first, then any metric only the trial lines carry."""
    names: list[str] = []
    summary_metrics = run.summary.get("metrics")
    if isinstance(summary_metrics, dict):
        names.extend(str(name) for name in summary_metrics)
    for record in run.trials.records:
        metrics = record.get("metrics")
        if isinstance(metrics, dict):
            names.extend(str(name) for name in metrics if str(name) not in names)
    seen: set[str] = set()
    return [n for n in names if not (n in seen or seen.add(n))]


def stats_of(values: list[float]) -> dict:
    if not values:
        return {"n": 0}
    mean = sum(values) / len(values)
    variance = sum((v - mean) ** 2 for v in values) / len(values)
    return {"mean": mean, "std": math.sqrt(variance), "min": min(values),
            "max": max(values), "n": len(values)}


def metric_stats(run: Run, metric: str) -> tuple[dict, bool]:
    """(stats, derived): derived is True when summary.json had none for it."""
    summary_metrics = run.summary.get("metrics")
    if isinstance(summary_metrics, dict) and isinstance(summary_metrics.get(metric), dict):
        return summary_metrics[metric], False
    if isinstance(summary_metrics, dict) and as_number(summary_metrics.get(metric)) is not None:
        return {"mean": summary_metrics[metric]}, False
    return stats_of([v for v, _ in per_trial_values(run, metric)]), True


def expectations(run: Run) -> list[dict]:
    raw = run.summary.get("expect")
    return [e for e in raw if isinstance(e, dict)] if isinstance(raw, list) else []


def expectation_passes(expectation: dict) -> bool:
    if isinstance(expectation.get("pass"), bool):
        return expectation["pass"]
    value = as_number(expectation.get("value"))
    if value is None:
        return False
    low, high = as_number(expectation.get("min")), as_number(expectation.get("max"))
    return (low is None or value >= low) and (high is None or value <= high)


def run_verdict(run: Run) -> str:
    """pass | fail | none (no expectations) | incomplete (no summary)."""
    if not run.has_summary:
        return "incomplete"
    if isinstance(run.summary.get("all_expectations_pass"), bool):
        if not expectations(run) and run.summary["all_expectations_pass"]:
            return "none"
        return "pass" if run.summary["all_expectations_pass"] else "fail"
    checks = expectations(run)
    if not checks:
        return "none"
    return "pass" if all(expectation_passes(e) for e in checks) else "fail"


def listed_images(run: Run) -> list[str]:
    """Images named by summary.json, else whatever sits in images/."""
    raw = run.summary.get("images")
    if isinstance(raw, list):
        # Trials list shared files (the calibration) again and again: once is enough.
        return list(dict.fromkeys(p for p in raw if isinstance(p, str)))
    image_folder = run.folder / "images"
    if image_folder.is_dir():
        return sorted(str(p.relative_to(run.folder)).replace(os.sep, "/")
                      for p in image_folder.iterdir()
                      if p.name.lower().endswith(IMAGE_SUFFIXES))
    return []


# ----------------------------------------------------------------------------
# Formatting


def esc(value) -> str:
    return html.escape(str(value), quote=True)


def fmt_number(value, digits: int = 4) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "—"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        if value.is_integer() and abs(value) < 1e15:
            return str(int(value))
        return f"{value:.{digits}g}"
    return str(value)


def fmt_value(value) -> str:
    """A parameter value: scalars plainly, structures as compact JSON."""
    if isinstance(value, (bool, int, float)) or value is None:
        return fmt_number(value, digits=6)
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(", ", ": "), ensure_ascii=False)


def fmt_bound(expectation: dict) -> str:
    low, high = expectation.get("min"), expectation.get("max")
    if low is not None and high is not None:
        return f"[{fmt_number(low)}, {fmt_number(high)}]"
    if low is not None:
        return f"≥ {fmt_number(low)}"
    if high is not None:
        return f"≤ {fmt_number(high)}"
    return "—"


def slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_-]+", "-", text).strip("-") or "x"


def relative_url(target: Path, page_folder: Path) -> str:
    relative = os.path.relpath(target, page_folder).replace(os.sep, "/")
    return quote(relative, safe="/")


def data_url(path: Path) -> str:
    mime = "image/jpeg" if path.suffix.lower() in (".jpg", ".jpeg") else "image/png"
    return f"data:{mime};base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def table(headers: list[str], rows: list[str], css: str = "") -> str:
    head = "".join(f"<th>{esc(h)}</th>" for h in headers)
    cls = f' class="{css}"' if css else ""
    return f"<table{cls}><thead><tr>{head}</tr></thead><tbody>\n" + "\n".join(rows) + "\n</tbody></table>"


VERDICT_LABEL = {"pass": "PASS", "fail": "FAIL", "none": "no expectations", "incomplete": "incomplete"}


def verdict_cell(verdict: str) -> str:
    return f'<td class="{verdict}">{esc(VERDICT_LABEL[verdict])}</td>'


# ----------------------------------------------------------------------------
# Plots


def import_pyplot():
    """(pyplot, None) or (None, why not)."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as pyplot
    except Exception as error:  # ImportError, or a broken install
        return None, f"{type(error).__name__}: {error}"
    return pyplot, None


def plot_metric(pyplot, run: Run, metric: str, out_file: Path) -> bool:
    """A strip plot (box behind it from 5 trials) with the drawable bounds."""
    values = per_trial_values(run, metric)
    if not values:
        return False
    jitter = random.Random(f"{run.name}/{metric}")  # same page for the same results
    figure, axes = pyplot.subplots(figsize=(4.2, 3.4), dpi=100)
    try:
        numbers = [v for v, _ in values]
        if len(numbers) >= 5:
            axes.boxplot(numbers, positions=[1], widths=0.5, showfliers=False,
                         patch_artist=True,
                         boxprops={"facecolor": "#e8eef7", "edgecolor": "#8a9bb5"},
                         medianprops={"color": "#4a6a9a"},
                         whiskerprops={"color": "#8a9bb5"}, capprops={"color": "#8a9bb5"})
        ok = [(1 + jitter.uniform(-0.15, 0.15), v) for v, s in values if s == "ok"]
        bad = [(1 + jitter.uniform(-0.15, 0.15), v) for v, s in values if s != "ok"]
        if ok:
            axes.scatter(*zip(*ok), s=16, color="#1f77b4", alpha=0.75, zorder=3, label="trial (ok)")
        if bad:
            axes.scatter(*zip(*bad), s=22, color="#d62728", marker="x", zorder=3,
                         label="trial (not ok)")
        mean = sum(numbers) / len(numbers)
        axes.scatter([1.32], [mean], s=40, color="black", marker="D", zorder=4, label="mean")
        levels = list(numbers)
        for expectation in expectations(run):
            if expectation.get("metric") != metric:
                continue
            stat = str(expectation.get("stat", "mean"))
            if stat not in STATS_DRAWN_ON_PLOT:
                continue
            for key, colour, sign in (("min", "#2ca02c", "≥"), ("max", "#ff7f0e", "≤")):
                bound = as_number(expectation.get(key))
                if bound is None:
                    continue
                levels.append(bound)
                axes.axhline(bound, color=colour, linestyle="--", linewidth=1.2,
                             label=f"{stat} {sign} {fmt_number(bound)}")
        low, high = min(levels), max(levels)
        margin = (high - low) * 0.08 or max(abs(high) * 0.08, 0.05)
        axes.set_ylim(low - margin, high + margin)
        axes.set_xlim(0.5, 1.5)
        axes.set_xticks([])
        axes.set_xlabel(f"{len(numbers)} trials")
        axes.set_title(metric, fontsize=10)
        axes.grid(axis="y", alpha=0.3)
        # Below the axes, so it never hides a trial.
        axes.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=3,
                    frameon=False)
        figure.savefig(out_file, format="png", bbox_inches="tight")
    finally:
        pyplot.close(figure)
    return True


def make_plots(pyplot, runs: list[Run], plot_folder: Path) -> tuple[dict, list[str]]:
    """{(run index, metric): png path}, and the plots that failed."""
    plot_folder.mkdir(parents=True, exist_ok=True)
    for stale in plot_folder.glob("*.png"):
        stale.unlink()
    plots, failures = {}, []
    for index, run in enumerate(runs):
        for metric in metric_names(run):
            out_file = plot_folder / f"{index:03d}_{slug(run.name)}__{slug(metric)}.png"
            try:
                if plot_metric(pyplot, run, metric, out_file):
                    plots[(index, metric)] = out_file
            except Exception as error:  # one bad plot must not cost the page
                failures.append(f"{run.name} / {metric}: {type(error).__name__}: {error}")
    return plots, failures


# ----------------------------------------------------------------------------
# The page

STYLE = """
body { font-family: -apple-system, "Segoe UI", Roboto, "DejaVu Sans", Arial, sans-serif;
       margin: 1.5em auto; max-width: 1200px; padding: 0 1em; color: #222; }
h1 { margin-bottom: 0.2em; }
h2 { border-bottom: 2px solid #ccc; padding-bottom: 0.2em; margin-top: 2em; }
h3 { margin-bottom: 0.4em; }
table { border-collapse: collapse; margin: 0.5em 0 1em 0; font-size: 0.92em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
th { background: #f3f3f3; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.pass { background: #d4edda; color: #155724; font-weight: bold; }
.fail { background: #f8d7da; color: #721c24; font-weight: bold; }
.none, .na { background: #eee; color: #555; }
.incomplete, .warn { background: #fff3cd; color: #856404; }
.notice { border-left: 4px solid #e0a800; background: #fff8e1; padding: 0.4em 0.8em; margin: 0.6em 0; }
.meta td:first-child { font-weight: bold; background: #fafafa; }
.badge { font-size: 0.6em; padding: 0.15em 0.5em; border-radius: 0.3em; vertical-align: middle; }
.plots, .images { display: flex; flex-wrap: wrap; gap: 0.6em; }
.plots img { border: 1px solid #ddd; }
.images figure { margin: 0; text-align: center; font-size: 0.8em; }
.images img { width: 240px; height: auto; border: 1px solid #ccc; }
.desc { color: #444; font-style: italic; }
details { margin: 0.8em 0; }
footer { margin-top: 3em; color: #777; font-size: 0.85em; }
"""


def header_html(root: Path, runs: list[Run], generated: datetime.datetime) -> str:
    def distinct(key: str) -> str:
        found = []
        for run in runs:
            versions = run.summary.get("versions")
            value = versions.get(key) if isinstance(versions, dict) else None
            if value is not None and str(value) not in found:
                found.append(str(value))
        return ", ".join(found) if found else "unknown"

    uname = platform.uname()
    machine = f"{uname.system} {uname.release} {uname.machine}, host {uname.node}, {os.cpu_count() or '?'} cores"
    rows = [
        ("Generated", generated.strftime("%Y-%m-%d %H:%M:%S %Z").strip()),
        ("Machine (where the report was made)", machine),
        ("oacbench", distinct("oacbench")),
        ("MuJoCo", distinct("mujoco")),
        ("Results folder", str(root)),
        ("Python", f"{platform.python_version()} ({sys.executable})"),
    ]
    body = "\n".join(f"<tr><td>{esc(k)}</td><td>{esc(v)}</td></tr>" for k, v in rows)
    return f'<table class="meta">{body}</table>'


def overview_html(runs: list[Run]) -> str:
    rows = []
    for run in runs:
        planned, ok, sim_error, other = trial_counts(run)
        checks = expectations(run)
        passed = sum(1 for e in checks if expectation_passes(e))
        trials_class = "warn" if sim_error or other else ""
        trials_text = f"{ok} ok / {sim_error} sim_error"
        if other:
            trials_text += f" / {other} other"
        if planned is not None:
            trials_text += f" (of {planned})"
        timing = run.summary.get("timing") if isinstance(run.summary.get("timing"), dict) else {}
        rows.append(
            "<tr>"
            f'<td><a href="#{esc(run.anchor)}">{esc(run.title)}</a></td>'
            f"<td>{esc(run.summary.get('experiment', '—'))}</td>"
            f'<td class="{trials_class}">{esc(trials_text)}</td>'
            f'<td class="num">{passed} / {len(checks)}</td>'
            f"{verdict_cell(run_verdict(run))}"
            f'<td class="num">{esc(fmt_number(as_number(timing.get("wall_seconds")), 3))}</td>'
            "</tr>")
    verdicts = [run_verdict(run) for run in runs]
    summary = (f"<p>{len(runs)} scenario(s): {verdicts.count('pass')} pass, "
               f"{verdicts.count('fail')} fail, {verdicts.count('none')} without expectations, "
               f"{verdicts.count('incomplete')} incomplete.</p>")
    return summary + table(["Scenario", "Experiment", "Trials", "Expectations met", "Result",
                            "Wall s"], rows, "overview")


def run_meta_html(run: Run) -> str:
    planned, ok, sim_error, other = trial_counts(run)
    timing = run.summary.get("timing") if isinstance(run.summary.get("timing"), dict) else {}
    rows = [
        ("Experiment", run.summary.get("experiment", "—")),
        ("Scenario file", run.summary.get("scenario_file", "—")),
        ("Seed", fmt_value(run.summary.get("seed"))),
        ("Trials planned", fmt_value(planned)),
        ("Trials ok / sim_error / other", f"{ok} / {sim_error} / {other}"),
        ("Trial lines read", str(len(run.trials.records))),
        ("Wall seconds", fmt_number(as_number(timing.get("wall_seconds")), 4)),
        ("Simulated seconds", fmt_number(as_number(timing.get("sim_seconds")), 4)),
        ("Real-time factor", fmt_number(as_number(timing.get("realtime_factor")), 4)),
        ("Folder", str(run.folder)),
    ]
    body = "\n".join(f"<tr><td>{esc(k)}</td><td>{esc(v)}</td></tr>" for k, v in rows)
    return f'<table class="meta">{body}</table>'


def run_notices_html(run: Run) -> str:
    notices = []
    if run.summary_problem and run.trials.records:
        notices.append(f"{run.summary_problem}; metrics below are computed from trials.jsonl.")
    elif run.summary_problem:
        notices.append(f"{run.summary_problem}; no trial lines either, nothing to show.")
    if not run.trials.present:
        notices.append("No trials.jsonl: no per-trial values, so no plots.")
    if run.trials.truncated_tail:
        notices.append("The last line of trials.jsonl is incomplete (killed run?) and was skipped.")
    if run.trials.unreadable_lines:
        lines = ", ".join(str(n) for n in run.trials.unreadable_lines[:20])
        notices.append(f"Unreadable lines in trials.jsonl skipped: {lines}"
                       + (" …" if len(run.trials.unreadable_lines) > 20 else "") + ".")
    # What the run said about itself (work that did not happen, the scenario
    # file's warnings such as overlapping start poses): the reader of the page
    # should see what the terminal showed.
    for key in ("warnings", "input_warnings"):
        said = run.summary.get(key) if isinstance(run.summary, dict) else None
        for warning in said if isinstance(said, list) else []:
            notices.append(f"Warning: {warning}")
    return "".join(f'<p class="notice">{esc(n)}</p>' for n in notices)


def params_html(run: Run) -> str:
    params = run.summary.get("params")
    if not isinstance(params, dict) or not params:
        return "<p>No parameters recorded.</p>"
    rows = [f"<tr><td>{esc(name)}</td><td>{esc(fmt_value(value))}</td></tr>"
            for name, value in sorted(params.items())]
    return table(["Parameter", "Value"], rows, "params")


def metrics_html(run: Run) -> str:
    names = metric_names(run)
    if not names:
        return "<p>No metrics recorded.</p>"
    rows, any_derived = [], False
    for name in names:
        stats, derived = metric_stats(run, name)
        any_derived |= derived
        mean, std = as_number(stats.get("mean")), as_number(stats.get("std"))
        mean_text = fmt_number(mean) + (f" ± {fmt_number(std)}" if std is not None else "")
        mark = " *" if derived else ""
        rows.append(
            f"<tr><td>{esc(name)}{mark}</td><td class=\"num\">{esc(mean_text)}</td>"
            f"<td class=\"num\">{esc(fmt_number(as_number(stats.get('min'))))}</td>"
            f"<td class=\"num\">{esc(fmt_number(as_number(stats.get('max'))))}</td>"
            f"<td class=\"num\">{esc(fmt_number(stats.get('n')))}</td></tr>")
    note = "<p>* computed here from trials.jsonl (not in summary.json).</p>" if any_derived else ""
    return table(["Metric", "mean ± std", "min", "max", "n"], rows, "metrics") + note


def expectations_html(run: Run) -> str:
    checks = expectations(run)
    if not checks:
        return "<p>No expectations.</p>"
    rows = []
    for expectation in checks:
        metric, stat = str(expectation.get("metric", "?")), str(expectation.get("stat", "mean"))
        passes = expectation_passes(expectation)
        verdict = "pass" if passes else "fail"
        row_id = f"expect-{run.anchor}-{slug(metric)}-{slug(stat)}"
        rows.append(
            f'<tr id="{esc(row_id)}" class="expectation" data-pass="{str(passes).lower()}">'
            f"<td>{esc(metric)}</td><td>{esc(stat)}</td><td>{esc(fmt_bound(expectation))}</td>"
            f'<td class="num">{esc(fmt_number(expectation.get("value")))}</td>'
            f"{verdict_cell(verdict)}</tr>")
    return table(["Metric", "Stat", "Bound", "Value", "Result"], rows, "expectations")


def plots_html(run: Run, index: int, plots: dict, page_folder: Path, embed: bool,
               plot_note: str | None) -> str:
    if plot_note:
        return f'<p class="notice">{esc(plot_note)}</p>'
    figures = []
    for metric in metric_names(run):
        path = plots.get((index, metric))
        if path is None:
            continue
        src = data_url(path) if embed else relative_url(path, page_folder)
        figures.append(f'<img class="plot" src="{esc(src)}" alt="{esc(metric)} per trial">')
    if not figures:
        return "<p>No per-trial values to plot.</p>"
    skipped = [e for e in expectations(run) if str(e.get("stat", "mean")) not in STATS_DRAWN_ON_PLOT]
    note = ""
    if skipped:
        names = ", ".join(f"{e.get('metric')} ({e.get('stat')})" for e in skipped)
        note = f"<p>Bounds on std or n are not drawn (not in the unit of one trial): {esc(names)}.</p>"
    return '<div class="plots">' + "\n".join(figures) + "</div>" + note


def is_picture(relative: str) -> bool:
    return relative.lower().endswith(IMAGE_SUFFIXES)


def images_html(run: Run, page_folder: Path, embed: bool, max_images: int) -> str:
    listed = listed_images(run)
    images = [p for p in listed if is_picture(p)]
    other_files = [p for p in listed if not is_picture(p)]
    if not listed:
        return ""
    figures, missing = [], []
    for relative in images[:max_images]:
        path = run.folder / relative
        if not path.is_file():
            missing.append(relative)
            continue
        if embed:
            src = href = data_url(path)
        else:
            src = href = relative_url(path, page_folder)
        figures.append(f'<figure><a href="{esc(href)}"><img src="{esc(src)}" alt="{esc(relative)}" '
                       f'loading="lazy"></a><figcaption>{esc(relative)}</figcaption></figure>')
    parts = ["<h3>Stereo images</h3>"]
    if figures:
        parts.append('<div class="images">' + "\n".join(figures) + "</div>")
    if len(images) > max_images:
        parts.append(f"<p>Showing {max_images} of {len(images)} images (see --max-images).</p>")
    if missing:
        parts.append(f'<p class="notice">Listed but missing: {esc(", ".join(missing))}</p>')
    links = []
    for relative in other_files:
        path = run.folder / relative
        if path.is_file():
            href = relative_url(path, page_folder)  # not embedded: not an image
            links.append(f'<a href="{esc(href)}">{esc(relative)}</a>')
        else:
            links.append(f"{esc(relative)} (missing)")
    if links:
        parts.append("<p>Other files: " + ", ".join(links) + "</p>")
    return "\n".join(parts)


def problem_trials_html(run: Run) -> str:
    problems = [r for r in run.trials.records if trial_status(r) != "ok"]
    if not problems:
        return ""
    rows = [f"<tr><td class=\"num\">{esc(fmt_value(r.get('trial')))}</td>"
            f"<td class=\"num\">{esc(fmt_value(r.get('seed')))}</td>"
            f'<td class="fail">{esc(trial_status(r))}</td><td>{esc(r.get("message", ""))}</td></tr>'
            for r in problems[:MAX_PROBLEM_ROWS]]
    more = (f"<p>… and {len(problems) - MAX_PROBLEM_ROWS} more.</p>"
            if len(problems) > MAX_PROBLEM_ROWS else "")
    return ("<h3>Trials not ok</h3>" + table(["Trial", "Seed", "Status", "Message"], rows) + more)


def all_trials_html(run: Run) -> str:
    records = run.trials.records
    if not records:
        return ""
    names = metric_names(run)
    rows = []
    for record in records[:MAX_TRIAL_ROWS]:
        metrics = record.get("metrics") if isinstance(record.get("metrics"), dict) else {}
        status = trial_status(record)
        cells = "".join(f'<td class="num">{esc(fmt_number(metrics.get(n)))}</td>' for n in names)
        rows.append(f"<tr><td class=\"num\">{esc(fmt_value(record.get('trial')))}</td>"
                    f"<td class=\"num\">{esc(fmt_value(record.get('seed')))}</td>"
                    f'<td class="{"" if status == "ok" else "fail"}">{esc(status)}</td>{cells}'
                    f'<td class="num">{esc(fmt_number(as_number(record.get("wall_seconds")), 3))}</td></tr>')
    more = (f"<p>Showing the first {MAX_TRIAL_ROWS} of {len(records)} trials.</p>"
            if len(records) > MAX_TRIAL_ROWS else "")
    return (f"<details><summary>All {len(records)} trials</summary>"
            + table(["Trial", "Seed", "Status", *names, "Wall s"], rows, "trials") + more
            + "</details>")



# ----------------------------------------------------------------------------
# Figures beside the source: for experiments that record a paper figure's data
# in their trial details, the first ok trial drawn like the paper's figure.


def first_ok_details(run: Run) -> dict | None:
    for record in run.trials.records:
        if trial_status(record) == "ok" and isinstance(record.get("details"), dict):
            return record["details"]
    return None


def _fig_tactile_calibration(pyplot, d: dict):
    series = d.get("fig3")
    if not isinstance(series, dict):
        return []
    figure, axes = pyplot.subplots(figsize=(5.2, 3.8), dpi=100)
    force = series.get("force_n", [])
    for key, colour, label in (("n", "red", "N"), ("s", "blue", "S"), ("e", "green", "E"), ("w", "purple", "W")):
        values = series.get(f"conductance_{key}_us", [])
        if values:
            axes.plot(force, values, color=colour, linewidth=1.0, label=label)
    axes.axvline(4.0, color="grey", linestyle=":", linewidth=1)
    axes.set_xlabel("force on the plate (N)")
    axes.set_ylabel("conductance (µS)")
    axes.set_title("[D] Fig. 3: conductance over force", fontsize=10)
    axes.legend(fontsize=8)
    return [("fig3", figure)]


def _fig_surface_normals(pyplot, d: dict):
    curves = d.get("fig5")
    if not isinstance(curves, list) or not curves:
        return []
    figure, grid = pyplot.subplots(1, len(curves), figsize=(3.0 * len(curves), 3.2), dpi=100, sharey=True)
    grid = grid if hasattr(grid, "__len__") else [grid]
    for axes, curve in zip(grid, curves):
        tilt = curve.get("tilt_rad", [])
        axes.plot(tilt, curve.get("p1_mean", []), "o-", color="red", markersize=3, label="P1 (N-S)")
        axes.plot(tilt, curve.get("p2_mean", []), "o-", color="blue", markersize=3, label="P2 (W-E)")
        axes.set_title(f"roll {curve.get('roll_rad', 0):.2f} rad", fontsize=9)
        axes.set_xlabel("tilt (rad)")
    grid[0].set_ylabel("P")
    grid[0].legend(fontsize=7)
    figure.suptitle("[D] Fig. 5: contact vector over tilt", fontsize=10)
    return [("fig5", figure)]


def _fig_haptic_weight(pyplot, d: dict):
    points = d.get("fig9")
    if not isinstance(points, list) or not points:
        return []
    figure, axes = pyplot.subplots(figsize=(4.8, 3.6), dpi=100)
    held = [(p["weight_n"], p["d_n"]) for p in points if p.get("held")]
    dropped = [(p["weight_n"], p["d_n"]) for p in points if not p.get("held")]
    if held:
        axes.scatter(*zip(*held), color="#1f77b4", s=18, label="lift")
        if len(held) >= 2:
            xs, ys = zip(*held)
            mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
            sxx = sum((x - mx) ** 2 for x in xs)
            slope = sum((x - mx) * (y - my) for x, y in held) / sxx if sxx else 0.0
            axes.plot([min(xs), max(xs)], [my + slope * (min(xs) - mx), my + slope * (max(xs) - mx)],
                      "k:", label=f"least squares ({slope:.3f})")
    if dropped:
        axes.scatter(*zip(*dropped), color="#d62728", marker="x", label="slipped")
    repeats = d.get("repeats_d_n") or []
    if repeats and points:
        axes.scatter([points[-1]["weight_n"]] * len(repeats), repeats, color="grey", s=8, alpha=0.6,
                     label="repeats at the full weight")
    axes.set_xlabel("weight (N)")
    axes.set_ylabel("d = s - n (N)")
    axes.set_title("[D] Fig. 9: d over weight", fontsize=10)
    axes.legend(fontsize=7)
    return [("fig9", figure)]


def _fig_elasticity(pyplot, d: dict):
    out = []
    squeezes = d.get("fig10")
    if isinstance(squeezes, list) and squeezes:
        figure, axes = pyplot.subplots(figsize=(4.8, 3.6), dpi=100)
        for squeeze in squeezes:
            axes.plot(squeeze.get("decrement_mm", []), squeeze.get("force_n", []), linewidth=1.2,
                      label=f"{1000 * squeeze.get('height_m', 0):.0f} mm")
        axes.set_xlabel("finger distance decrement (mm)")
        axes.set_ylabel("force (N)")
        axes.set_title("[D] Fig. 10: force over decrement, per height", fontsize=10)
        axes.legend(fontsize=7, title="TCP height", title_fontsize=7)
        out.append(("fig10", figure))
    clusters = d.get("fig11")
    if isinstance(clusters, dict):
        figure, axes = pyplot.subplots(figsize=(4.2, 3.2), dpi=100)
        for key, colour, label in (("top_mm", "red", "top"), ("bottom_mm", "blue", "bottom")):
            values = clusters.get(key) or []
            axes.scatter(range(len(values)), values, color=colour, s=14, label=label)
        axes.set_xlabel("repeat")
        axes.set_ylabel("decrement to 5 N (mm)")
        axes.set_title("[D] Fig. 11: repeatability", fontsize=10)
        axes.legend(fontsize=7)
        out.append(("fig11", figure))
    return out


def _fig_poking(pyplot, d: dict):
    out = []
    response = d.get("response")
    if isinstance(response, list) and response:
        figure, grid = pyplot.subplots(1, 3, figsize=(10.5, 3.0), dpi=100)
        s = [r["s"] for r in response]
        for k, (axes, name) in enumerate(zip(grid, ("dx (m)", "dy (m)", "dθ (rad)"))):
            axes.plot(s, [r["actual"][k] for r in response], ".", color="black", markersize=4, label="actual")
            axes.plot(s, [r["learned"][k] for r in response], "-", color="#d62728", label="learned")
            axes.set_xlabel("contact point s (m)")
            axes.set_ylabel(name)
        grid[0].legend(fontsize=7)
        figure.suptitle("[E] Fig. 2: actual and learned response", fontsize=10)
        out.append(("fig2", figure))
    paths = d.get("paths")
    if isinstance(paths, dict) and paths.get("desired"):
        figure, axes = pyplot.subplots(figsize=(5.2, 4.0), dpi=100)
        desired = paths["desired"]
        axes.plot([p[0] for p in desired], [p[1] for p in desired], "k--", linewidth=1, label="desired")
        for key, colour in (("feedback", "#1f77b4"), ("open_loop", "#d62728")):
            run = paths.get(key)
            if not isinstance(run, dict):
                continue
            obj, finger = run.get("object") or [], run.get("finger") or []
            axes.plot([p[0] for p in obj], [p[1] for p in obj], "-", color=colour, label=f"object, {key}")
            axes.plot([p[0] for p in finger], [p[1] for p in finger], ".", color=colour, markersize=2, alpha=0.4,
                      label=f"pusher, {key}")
        axes.set_aspect("equal", adjustable="datalim")
        axes.set_xlabel("x (m)")
        axes.set_ylabel("y (m)")
        axes.set_title("[E] Fig. 3: desired, actual and pusher paths", fontsize=10)
        axes.legend(fontsize=6)
        out.append(("fig3", figure))
    return out


def _fig_discovery(pyplot, d: dict):
    out = []
    requests = d.get("teacher_requests_per_episode")
    if isinstance(requests, list) and requests:
        figure, axes = pyplot.subplots(figsize=(5.2, 3.0), dpi=100)
        axes.bar(range(len(requests)), requests, color="#1f77b4")
        axes.set_xlabel("episode (arrangement)")
        axes.set_ylabel("teacher requests")
        axes.set_title("[G] §5.1: asking the teacher, per episode", fontsize=10)
        out.append(("teacher", figure))
    for oac in d.get("oacs") or []:
        if not str(oac.get("name", "")).startswith("PFR") or not oac.get("p_history"):
            continue
        figure, axes = pyplot.subplots(figsize=(5.2, 3.0), dpi=100)
        p, phi = oac["p_history"], oac.get("phi_s_history") or []
        axes.plot(range(1, len(p) + 1), p, "o-", color="black", markersize=3, label="P = |O' - <O'>|")
        axes.plot(range(1, len(phi) + 1), phi, "--", color="#d62728", label="Φ_S")
        axes.set_yscale("symlog", linthresh=0.1)
        axes.set_xlabel(f"performance of {oac['name']}")
        axes.legend(fontsize=7)
        axes.set_title("[G] Fig. 5B analogue: PFR's inner model", fontsize=10)
        out.append(("fig5b", figure))
        break
    return out


def _fig_embodiment(pyplot, d: dict):
    frames = d.get("frames")
    if not isinstance(frames, list) or not frames:
        return []
    figure, axes = pyplot.subplots(figsize=(6.0, 3.2), dpi=100)
    t = [f["time"] for f in frames]
    axes.plot(t, [f["tool_integrated_fraction"] for f in frames], "o-", color="#d62728", markersize=3,
              label="tool primitives labelled body")
    axes.plot(t, [f["gripper_body_fraction"] for f in frames], "s-", color="black", markersize=3,
              label="gripper primitives labelled body")
    axes.plot(t, [f["false_body_fraction"] for f in frames], "x-", color="#1f77b4", markersize=3,
              label="world primitives labelled body")
    for phase_start in [f for i, f in enumerate(frames) if i == 0 or frames[i - 1]["phase"] != f["phase"]]:
        axes.axvline(phase_start["time"], color="grey", linewidth=0.5)
        axes.text(phase_start["time"], 1.03, phase_start["phase"], fontsize=6, rotation=0)
    axes.set_ylim(-0.05, 1.1)
    axes.set_xlabel("simulated time (s)")
    axes.set_ylabel("fraction")
    axes.legend(fontsize=6, loc="center right")
    axes.set_title("[G] Fig. 4: the body image over time", fontsize=10)
    return [("integration", figure)]


def _fig_box_grasp_quality(pyplot, d: dict):
    """[C] Fig. 6: (ε, V) of the force-closure grasps, spherical (this trial's
    interleaved shard) against box-face grasps, the best ε of each marked."""
    sphere = [g for g in d.get("sphere_force_closure") or [] if isinstance(g, list) and len(g) >= 3]
    box = []
    for level in d.get("box") or []:
        for g in level.get("grasps") or []:
            if isinstance(g, list) and len(g) >= 3 and g[2]:
                box.append((g[0], g[1], level.get("level", "")))
    if not sphere and not box:
        return []
    figure, axes = pyplot.subplots(figsize=(5.2, 4.0), dpi=100)
    if sphere:
        axes.plot([g[1] for g in sphere], [g[2] for g in sphere], "x", color="#7f7f7f", markersize=3, label="spherical")
        best = max(sphere, key=lambda g: g[1])
        axes.plot([best[1]], [best[2]], "s", color="black", markersize=7, label="best spherical")
    if box:
        axes.plot([b[0] for b in box], [b[1] for b in box], "D", color="#1f77b4", markersize=4, label="box faces")
        best = max(box, key=lambda b: b[0])
        axes.plot([best[0]], [best[1]], "D", color="#d62728", markersize=8, label=f"best box ({best[2]})")
    axes.set_xlabel("ε")
    axes.set_ylabel("V")
    axes.legend(fontsize=7)
    axes.set_title("[C] Fig. 6: grasp quality space, force-closure grasps", fontsize=10)
    return [("fig6", figure)]


SOURCE_FIGURES = {
    "tactile_calibration": _fig_tactile_calibration,
    "surface_normals": _fig_surface_normals,
    "haptic_weight": _fig_haptic_weight,
    "elasticity": _fig_elasticity,
    "poking": _fig_poking,
    "discovery_by_doing": _fig_discovery,
    "temporary_embodiment": _fig_embodiment,
    "box_grasp_quality": _fig_box_grasp_quality,
}


def make_source_figures(pyplot, runs: list[Run], plot_folder: Path) -> tuple[dict, list[str]]:
    """(run index, "figure:NAME") -> file, for the experiments in SOURCE_FIGURES."""
    figures, failures = {}, []
    for index, run in enumerate(runs):
        draw = SOURCE_FIGURES.get(str(run.summary.get("experiment", "")))
        details = first_ok_details(run) if draw else None
        if details is None:
            continue
        try:
            drawn = draw(pyplot, details)
        except (KeyError, TypeError, ValueError, IndexError) as error:
            failures.append(f"{run.name}: source figure: {error}")
            continue
        for name, figure in drawn:
            plot_folder.mkdir(parents=True, exist_ok=True)
            out_file = plot_folder / f"{slug(run.anchor or run.name)}-{name}.png"
            try:
                figure.tight_layout()
                figure.savefig(out_file)
                figures[(index, "figure:" + name)] = out_file
            finally:
                pyplot.close(figure)
    return figures, failures


def source_figures_html(index: int, plots: dict, page_folder: Path, embed: bool) -> str:
    figures = []
    for (i, key), path in sorted(plots.items(), key=lambda item: str(item[0][1])):
        if i != index or not str(key).startswith("figure:"):
            continue
        src = data_url(path) if embed else relative_url(path, page_folder)
        figures.append(f'<img class="plot" src="{esc(src)}" alt="{esc(key)}">')
    if not figures:
        return ""
    return ("<h3>Beside the source (first ok trial)</h3>" + '<div class="plots">' + "\n".join(figures) + "</div>")


def run_section_html(run: Run, index: int, plots: dict, page_folder: Path, embed: bool,
                     plot_note: str | None, max_images: int) -> str:
    verdict = run_verdict(run)
    description = run.summary.get("description")
    parts = [
        f'<section id="{esc(run.anchor)}">',
        f'<h2>{esc(run.title)} <span class="badge {verdict}">{esc(VERDICT_LABEL[verdict])}</span></h2>',
        f'<p class="desc">{esc(description)}</p>' if description else "",
        run_notices_html(run),
        run_meta_html(run),
        "<h3>Parameters</h3>", params_html(run),
        "<h3>Metrics</h3>", metrics_html(run),
        "<h3>Expectations</h3>", expectations_html(run),
        "<h3>Per-trial values</h3>", plots_html(run, index, plots, page_folder, embed, plot_note),
        source_figures_html(index, plots, page_folder, embed),
        problem_trials_html(run),
        images_html(run, page_folder, embed, max_images),
        all_trials_html(run),
        "</section>",
    ]
    return "\n".join(p for p in parts if p)


def page_html(root: Path, runs: list[Run], plots: dict, embed: bool, plot_note: str | None,
              plot_failures: list[str], max_images: int, compare_section: str = "") -> str:
    generated = datetime.datetime.now().astimezone()
    failures = ""
    if plot_failures:
        items = "".join(f"<li>{esc(f)}</li>" for f in plot_failures)
        failures = f'<div class="notice">Some plots could not be drawn:<ul>{items}</ul></div>'
    global_note = f'<p class="notice">{esc(plot_note)}</p>' if plot_note else ""
    sections = "\n".join(run_section_html(run, i, plots, root, embed, plot_note, max_images)
                         for i, run in enumerate(runs))
    return f"""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>oacbench report: {esc(root.name)}</title>
<style>{STYLE}</style>
</head>
<body>
<h1>oacbench report</h1>
{header_html(root, runs, generated)}
{global_note}{failures}
{compare_section}
<h2>Overview</h2>
{overview_html(runs)}
{sections}
<footer>Made by tools/report.py from summary.json and trials.jsonl. Plots show one point per
trial; dashed lines are the expectation bounds on the mean, min or max over trials.</footer>
</body>
</html>
"""



# ----------------------------------------------------------------------------
# The compare page (`oacbench compare`: DIR/compare.json, docs/compare.md)

COMPARE_FILE = "compare.json"
COMPARE_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")


def read_compare(root: Path) -> dict | None:
    path = root / COMPARE_FILE
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) and isinstance(data.get("scenes"), list) else None


def assign_strategies(runs: list[Run], compare: dict) -> None:
    """Marks each run folder DIR/<scene>-<strategy> of a compare with its strategy."""
    strategies = [str(s) for s in compare.get("strategies", [])]
    folders = {f"{scene.get('scene')}-{strategy}": strategy
               for scene in compare["scenes"] if isinstance(scene, dict) for strategy in strategies}
    for run in runs:
        run.strategy = folders.get(run.folder.name, "")


def in_given_order(compare: dict, stats: dict) -> list[tuple[str, dict]]:
    """(strategy, stats) in the order the user gave (compare.json's objects are keyed by name)."""
    order = [str(s) for s in compare.get("strategies", []) if str(s) in stats]
    order += [name for name in stats if name not in order]
    return [(name, stats[name]) for name in order]


def compare_groups(compare: dict) -> list[tuple[str, dict]]:
    """(label, {strategy: stats}) per scene, plus all scenes pooled when there are several."""
    groups = [(str(s.get("scene", "?")), s.get("strategies", {})) for s in compare["scenes"]]
    if len(groups) > 1 and isinstance(compare.get("overall"), dict):
        groups.append(("all scenes", compare["overall"].get("strategies", {})))
    return groups


def plot_compare_rates(pyplot, compare: dict, rate: str, interval: str, title: str,
                       out_file: Path) -> bool:
    """Grouped bars (one group per scene, one bar per strategy) with Wilson whiskers."""
    strategies = [str(s) for s in compare.get("strategies", [])]
    groups = compare_groups(compare)
    if not strategies or not groups:
        return False
    width = 0.8 / len(strategies)
    figure, axes = pyplot.subplots(figsize=(max(4.5, 1.1 * len(groups) * max(1, len(strategies)) / 2 + 2), 3.6),
                                   dpi=100)
    try:
        for k, strategy in enumerate(strategies):
            xs, heights, low_err, high_err = [], [], [], []
            for g, (_, stats) in enumerate(groups):
                st = stats.get(strategy)
                if not isinstance(st, dict):
                    continue
                value = as_number(st.get(rate))
                ci = st.get(interval) or [None, None]
                low, high = as_number(ci[0]), as_number(ci[1])
                if value is None or low is None or high is None:
                    continue
                xs.append(g - 0.4 + width * (k + 0.5))
                heights.append(value)
                low_err.append(max(0.0, value - low))
                high_err.append(max(0.0, high - value))
            axes.bar(xs, heights, width=width * 0.92, color=COMPARE_COLOURS[k % len(COMPARE_COLOURS)],
                     yerr=[low_err, high_err], capsize=3, ecolor="#333", label=strategy)
        axes.set_xticks(range(len(groups)))
        axes.set_xticklabels([label for label, _ in groups], rotation=30, ha="right", fontsize=7)
        axes.set_ylim(0, 1.05)
        axes.set_ylabel("success rate")
        axes.set_title(title, fontsize=10)
        axes.grid(axis="y", alpha=0.3)
        axes.legend(fontsize=7, frameon=False)
        figure.savefig(out_file, format="png", bbox_inches="tight")
    finally:
        pyplot.close(figure)
    return True


def fmt_interval(ci) -> str:
    if not isinstance(ci, list) or len(ci) != 2:
        return "–"
    return f"[{fmt_number(ci[0], 3)}, {fmt_number(ci[1], 3)}]"


def compare_html(root: Path, compare: dict, pyplot, embed: bool, plot_note: str | None) -> str:
    """The compare page: the statistics table, the paired tests and the bar charts."""
    rows = []
    for label, stats in compare_groups(compare):
        for strategy, st in in_given_order(compare, stats):
            outcomes = st.get("outcomes") or {}
            outcome_text = ", ".join(f"{k} {v}" for k, v in sorted(outcomes.items())) or "–"
            name = " ".join(str(x) for x in (st.get("strategy"), st.get("strategy_version")) if x) or "–"
            # An oracle mode is an upper bound, not a vision result: say so where the numbers are.
            oracle = ("ORACLE: " + "+".join(str(m) for m in st.get("oracle_modes") or [])) if st.get("oracle") else "no"
            rows.append("<tr>" + "".join([
                f"<td>{esc(label)}</td>", f"<td>{esc(strategy)}</td>", f"<td>{esc(name)}</td>",
                f'<td class="{"fail" if st.get("oracle") else "none"}">{esc(oracle)}</td>',
                f'<td class="num">{esc(st.get("trials"))}</td>',
                f'<td class="num">{esc(st.get("trial_successes"))}/{esc(st.get("trials"))} '
                f'({fmt_number(st.get("trial_success_rate"), 3)})</td>',
                f'<td class="num">{fmt_interval(st.get("trial_success_ci95"))}</td>',
                f'<td class="num">{esc(st.get("successful"))}/{esc(st.get("attempts"))} '
                f'({fmt_number(st.get("attempt_success_rate"), 3)})</td>',
                f'<td class="num">{fmt_interval(st.get("attempt_success_ci95"))}</td>',
                f'<td class="num">{fmt_number(st.get("attempts_to_first_success"), 3)}</td>',
                f"<td>{esc(outcome_text)}</td>",
                f'<td class="num">{fmt_number(st.get("hypotheses_generated_mean"), 4)}</td>',
                f'<td class="num">{fmt_number(st.get("invalid_grasps"), 4)}</td>',
                f'<td class="num">{fmt_number(st.get("strategy_ms_per_cycle_median"), 3)}</td>',
                f'<td class="num">{fmt_number(st.get("sim_seconds_per_attempt"), 3)}</td>',
                f'<td class="num">{fmt_number(st.get("wall_seconds_per_attempt"), 3)}</td>',
            ]) + "</tr>")
    stats_table = table(["scene", "strategy", "name version", "oracle mode", "trials", "successful trials: successes/trials (rate)", "95 % Wilson",
                         "attempt successes: successes/attempts (rate)", "95 % Wilson",
                         "attempts to first success", "attempt outcomes",
                         "hypotheses generated", "invalid grasps", "strategy ms / cycle (median)",
                         "sim s / attempt", "wall s / attempt"], rows)
    pair_rows = []
    scenes = [(str(s.get("scene", "?")), s.get("pairs", [])) for s in compare["scenes"]]
    if len(scenes) > 1 and isinstance(compare.get("overall"), dict):
        scenes.append(("all scenes", compare["overall"].get("pairs", [])))
    without_verdict = False
    for label, pairs in scenes:
        for p in pairs:
            p_value = as_number(p.get("p_value"))
            css = "pass" if p_value is not None and p_value < 0.05 else "none"
            without_verdict = without_verdict or p.get("verdict_possible") is False
            pair_rows.append("<tr>" + "".join([
                f"<td>{esc(label)}</td>", f"<td>{esc(p.get('a'))}</td>", f"<td>{esc(p.get('b'))}</td>",
                f'<td class="num">{esc(p.get("pairs"))}</td>', f'<td class="num">{esc(p.get("both"))}</td>',
                f'<td class="num">{esc(p.get("a_only"))}</td>', f'<td class="num">{esc(p.get("b_only"))}</td>',
                f'<td class="num">{esc(p.get("neither"))}</td>', f'<td class="num">{fmt_number(p_value, 4)}</td>',
                f'<td class="{css}">{esc(p.get("verdict"))}</td>',
            ]) + "</tr>")
    rule = ("a trial succeeds when it grasped at least one object" if compare.get("paired_success") != "first"
            else "a trial succeeds when its first attempt succeeded")
    pairs_table = table(["scene", "strategy A", "strategy B", "paired trials", "both succeeded",
                         "only A succeeded", "only B succeeded", "neither succeeded",
                         "p (exact McNemar)", "verdict"], pair_rows)
    no_verdict_note = (
        '<p class="notice">With n discordant pairs the smallest two-sided p is 2 &times; 0.5<sup>n</sup>: '
        "p &lt; 0.05 needs at least 6 paired trials (e.g. <code>--trials 6</code>), and with one trial p is "
        "always 1.0. Rows marked &ldquo;no verdict possible&rdquo; have fewer.</p>" if without_verdict else "")
    charts = ""
    if plot_note:
        charts = f'<p class="notice">{esc(plot_note)}</p>'
    elif pyplot is not None:
        folder = root / PLOT_FOLDER
        folder.mkdir(parents=True, exist_ok=True)
        figures = []
        for rate, interval, title, name in (
                ("attempt_success_rate", "attempt_success_ci95", "success rate per attempt (95 % Wilson)",
                 "compare_attempt_success.png"),
                ("trial_success_rate", "trial_success_ci95", "trials with a success (95 % Wilson)",
                 "compare_trial_success.png")):
            out_file = folder / name
            try:
                if plot_compare_rates(pyplot, compare, rate, interval, title, out_file):
                    src = data_url(out_file) if embed else relative_url(out_file, root)
                    figures.append(f'<img class="plot" src="{esc(src)}" alt="{esc(title)}">')
            except Exception as error:  # a bad chart must not cost the page
                figures.append(f'<p class="notice">chart failed: {esc(type(error).__name__)}: {esc(error)}</p>')
        charts = '<div class="plots">' + "\n".join(figures) + "</div>"
    return "\n".join([
        '<section id="compare">',
        "<h2>Compare</h2>",
        f"<p>Strategies {esc(', '.join(str(s) for s in compare.get('strategies', [])))} on the same scenes "
        "with the same per-trial seeds (docs/compare.md).</p>",
        charts, stats_table,
        f"<h3>Paired tests</h3><p>Paired by trial index; {esc(rule)}. Exact McNemar: two-sided binomial "
        "test on the discordant pairs; p &lt; 0.05 counts as a difference.</p>",
        pairs_table, no_verdict_note,
        "</section>",
    ])


# ----------------------------------------------------------------------------
# Entry


def system_python_has_matplotlib() -> bool:
    try:
        return subprocess.run([SYSTEM_PYTHON, "-c", "import matplotlib"], capture_output=True,
                              timeout=60).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def rerun_under_system_python_if_it_can_plot(argv: list[str]) -> None:
    """A pyenv/venv python3 often lacks Debian's python3-matplotlib; the system one has it."""
    if "--no-plots" in argv or os.environ.get(NO_REEXEC_ENV):
        return
    if importlib.util.find_spec("matplotlib") is not None:
        return  # a broken one is caught at plot time and the page says so
    if not os.path.isfile(SYSTEM_PYTHON) or os.path.realpath(sys.executable) == os.path.realpath(SYSTEM_PYTHON):
        return
    if not system_python_has_matplotlib():
        return
    os.environ[NO_REEXEC_ENV] = "1"
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(SYSTEM_PYTHON, [SYSTEM_PYTHON, os.path.abspath(__file__), *argv])


def parse_args(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog="report.py", description="Write DIR/report.html from oacbench results in DIR.")
    parser.add_argument("dir", type=Path, help="a run folder, or a suite folder of run folders")
    parser.add_argument("--embed", action="store_true",
                        help="embed plots and images as base64 (one self-contained file)")
    parser.add_argument("--no-plots", action="store_true", help="do not draw plots")
    parser.add_argument("--source-figures-only", action="store_true",
                        help="draw only the source papers' figures, not one plot per metric "
                             "(`oacbench suite --quick`: the per-metric plots took most of its time)")
    parser.add_argument("--max-images", type=int, default=DEFAULT_MAX_IMAGES,
                        help=f"stereo images shown per scenario (default {DEFAULT_MAX_IMAGES})")
    return parser.parse_args(argv)


def main(argv: list[str]) -> int:
    rerun_under_system_python_if_it_can_plot(argv)
    args = parse_args(argv)
    root = args.dir.resolve()
    if not root.is_dir():
        print(f"report: no such folder: {args.dir}", file=sys.stderr)
        return EXIT_NO_RESULTS
    runs = [load_run(folder) for folder in find_run_folders(root)]
    # Broken runs stay on the page (with the reason) as long as one run is usable.
    if not any(run.has_summary or run.trials.records for run in runs):
        print(f"report: no results in {args.dir}: expected a readable summary.json or "
              "trials.jsonl there or in its sub-folders", file=sys.stderr)
        for run in runs:
            print(f"report:   {run.folder}: {run.summary_problem}", file=sys.stderr)
        return EXIT_NO_RESULTS
    compare = read_compare(root)
    if compare:
        assign_strategies(runs, compare)
    used_anchors: set[str] = set()
    for run in runs:
        anchor, n = "s-" + slug(run.title), 2
        while anchor in used_anchors:
            anchor, n = f"s-{slug(run.title)}-{n}", n + 1
        used_anchors.add(anchor)
        run.anchor = anchor

    plots, plot_failures, plot_note, pyplot = {}, [], None, None
    if args.no_plots:
        plot_note = "Plots were turned off (--no-plots)."
    else:
        pyplot, why = import_pyplot()
        if pyplot is None:
            plot_note = (f"No plots: matplotlib could not be imported by {sys.executable} ({why}). "
                         f"Install python3-matplotlib and run the report with {SYSTEM_PYTHON}.")
            print(f"report: warning: {plot_note}", file=sys.stderr)
        else:
            if args.source_figures_only:
                plot_note = "Only the source figures were drawn (--source-figures-only)."
            else:
                plots, plot_failures = make_plots(pyplot, runs, root / PLOT_FOLDER)
            figures, figure_failures = make_source_figures(pyplot, runs, root / PLOT_FOLDER)
            plots.update(figures)
            plot_failures += figure_failures
            for failure in plot_failures:
                print(f"report: warning: plot failed: {failure}", file=sys.stderr)

    compare_section = compare_html(root, compare, pyplot, args.embed, plot_note) if compare else ""
    page = page_html(root, runs, plots, args.embed, plot_note, plot_failures, max(args.max_images, 0),
                     compare_section)
    out_file = root / REPORT_FILE
    partial = out_file.with_suffix(".html.part")
    partial.write_text(page, encoding="utf-8")
    partial.replace(out_file)  # a reader never sees half a page
    print(f"report: wrote {out_file} ({len(runs)} scenario(s), {len(plots)} plot(s))")
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
