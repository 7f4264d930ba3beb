#!/usr/bin/python3
"""Overset assembly benchmark (issue 4): full assembly and re-assembly per million cells.

Runs ``oversea_assembly_bench`` (bench/assembly/assembly_bench.cpp) --repeat
times at --cells cells (default 1.2 M) and compares the median times with the
goals of issue 4, on one core:

* full assembly from scratch        <= 2.0 s per million cells;
* re-assembly after a small rigid
  motion, with the previous result
  as search hints                   <= 0.5 s per million cells.

The configuration (see bench/README.md) is a stretched Cartesian background,
a spheroid hull, a sail and a sphere, each body in its own body-fitted grid;
hull+sail and the sphere then move by --move-cells background cells and
--rotate-deg degrees.  The driver times each assemble() call itself
(std::chrono::steady_clock, and the process CPU time beside it), so grid
generation and start-up are not counted; the one-off search structures (cell
locators, body trees) are timed apart as "preprocessing".  Reported per
metric: median, min, max and spread = (max - min) / median over the repeats,
plus the wall time and peak memory of the whole process (harness.py).

The machine is shared: wall times include waiting for the core, CPU times do
not, so when the load average exceeds the core count read the CPU columns.
The per-grid counts must be identical in every repeat (the assembly is
deterministic); the report says so or lists the differences.

Results go to bench/results/assembly-<date>.json and .md (and stdout).
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
BENCH = HERE.parent
REPO = BENCH.parent
sys.path.insert(0, str(BENCH))

import harness  # noqa: E402

# Goals of issue 4 [s per million cells, one core].
GOALS = {"full_s_per_mcell": 2.0, "reassembly_s_per_mcell": 0.5}

# (key, label) of every metric summarised over the repeats.
METRICS = [
    ("full_s", "full assembly s"),
    ("full_s_per_mcell", "full assembly s/M cells"),
    ("full_cpu_s_per_mcell", "full assembly CPU s/M cells"),
    ("reassembly_s", "re-assembly s"),
    ("reassembly_s_per_mcell", "re-assembly s/M cells"),
    ("reassembly_cpu_s_per_mcell", "re-assembly CPU s/M cells"),
    ("unhinted_s_per_mcell", "unhinted re-assembly s/M cells"),
    ("preprocessing_s_per_mcell", "preprocessing (locators, body trees) s/M cells"),
    ("full_with_preprocessing_s_per_mcell", "full + preprocessing s/M cells"),
    ("generation_s", "grid generation s (not timed as assembly)"),
    ("wall_s", "whole process wall s"),
    ("bytes_per_cell", "peak RSS bytes/cell (whole process)"),
]
GOAL_OF = {"full_s_per_mcell": "full_s_per_mcell", "full_cpu_s_per_mcell": "full_s_per_mcell",
           "full_with_preprocessing_s_per_mcell": "full_s_per_mcell",
           "reassembly_s_per_mcell": "reassembly_s_per_mcell",
           "reassembly_cpu_s_per_mcell": "reassembly_s_per_mcell"}
COUNTS = ["cells", "field", "receptor", "hole", "body_hole", "orphan", "inverse_distance",
          "indirect_donor"]


def driver_command(a) -> list[str]:
    cmd = [str(a.driver), "--cells", str(a.cells), "--max-orphans", str(a.max_orphans),
           "--move-cells", repr(a.move_cells), "--rotate-deg", repr(a.rotate_deg)]
    if a.sail_junction:
        cmd.append("--sail-junction")
    return cmd


def driver_json(log: str) -> dict:
    """The driver's JSON object from its log (stdout, then its stderr line)."""
    text = Path(log).read_text(errors="replace")
    start = text.find("{")
    if start < 0:
        raise harness.HarnessError(f"no JSON in the driver's output ({log})")
    try:
        value, _ = json.JSONDecoder().raw_decode(text[start:])
    except json.JSONDecodeError as e:
        raise harness.HarnessError(f"bad JSON in the driver's output ({log}): {e}") from e
    return value


def metrics(out: dict, r: harness.RunResult) -> dict:
    """The numbers of one run, flat, from the driver's JSON and the harness."""
    n_million = out["cells"] / 1e6
    m = {"full_s": out["full"]["seconds"], "full_s_per_mcell": out["full"]["s_per_mcell"],
         "full_cpu_s_per_mcell": out["full"]["cpu_s_per_mcell"],
         "reassembly_s": out["reassembly"]["seconds"],
         "reassembly_s_per_mcell": out["reassembly"]["s_per_mcell"],
         "reassembly_cpu_s_per_mcell": out["reassembly"]["cpu_s_per_mcell"],
         "preprocessing_s_per_mcell": out["preprocessing_s_per_mcell"],
         "full_with_preprocessing_s_per_mcell":
             (out["full"]["seconds"] + out["preprocessing_s"]) / n_million,
         "generation_s": out["generation_s"],
         "bytes_per_cell": r.peak_rss_bytes / out["cells"]}
    if "unhinted_after_motion" in out:
        m["unhinted_s_per_mcell"] = out["unhinted_after_motion"]["s_per_mcell"]
    return m


def contender(a, work: Path) -> harness.Contender:
    def run(i):
        log = work / f"run-{i}.log"
        r = harness.run_command(driver_command(a), name="oversea_assembly_bench", log=log,
                                timeout=a.timeout)
        out = driver_json(str(log))
        return r, {"driver": out, **metrics(out, r)}

    return harness.Contender("assembly", run)


def progress(c: harness.Contender, row: dict) -> None:
    print(f"  [{row['repeat'] + 1}] {row['driver']['cells']} cells: full {row['full_s']:.3f} s "
          f"({row['full_s_per_mcell']:.3f} s/M, CPU {row['full_cpu_s_per_mcell']:.3f}), "
          f"re-assembly {row['reassembly_s']:.3f} s ({row['reassembly_s_per_mcell']:.3f} s/M, "
          f"CPU {row['reassembly_cpu_s_per_mcell']:.3f}), process {row['wall_s']:.1f} s, "
          f"load {row['load_before']:.2f}", flush=True)


def count_differences(runs: list[dict]) -> list[str]:
    """Per-grid counts that differ between repeats (the assembly is deterministic)."""
    out = []
    first = runs[0]["driver"]
    for r in runs[1:]:
        for stage in ("full", "reassembly"):
            for g0, g in zip(first[stage]["grids"], r["driver"][stage]["grids"]):
                for k in COUNTS:
                    if g0[k] != g[k]:
                        out.append(f"repeat {r['repeat'] + 1}, {stage}, {g['name']}.{k}: "
                                   f"{g[k]} (repeat 1: {g0[k]})")
    return out


def report_markdown(result: dict) -> str:
    m = result["machine"]
    first = result["runs"][0]["driver"]
    mo = first["motion"]
    lines = [f"# Overset assembly, {first['cells']} cells, {first['n_grids']} grids — "
             f"{result['date']}", "",
             f"Grids: " + ", ".join(f"{k} {v}" for k, v in first["cells_per_grid"].items())
             + f" cells; sail {first['sail_root']}. Motion of {mo['moved_grids']} grids: "
             f"{mo['translation_m']:.4g} m ({mo['translation_cells']:g} background cells) and "
             f"{mo['rotation_deg']:g}°. {result['repeat']} repeat(s). Machine: {m['nproc']} cores, "
             f"{m['cpu']}, {m['memory']}; load at start {m['loadavg_at_start'][0]:.2f}, before "
             f"the runs " + ", ".join(f"{r['load_before']:.2f}" for r in result["runs"]) + ".", ""]
    header = ["metric", "median (min–max)", "spread", "goal", "median meets goal"]
    rows = []
    for key, label in METRICS:
        s = result["summary"][key]
        goal = GOALS.get(GOAL_OF.get(key, ""))
        met = "" if goal is None or s["median"] is None else ("yes" if s["median"] <= goal else "no")
        rows.append([label, harness.fmt_stat(s), harness.fmt(s["spread"], 2),
                     harness.fmt(goal), met])
    lines.append(harness.markdown_table(header, rows))
    lines += ["Times are measured inside the driver around each assemble() call (grid "
              "generation excluded); CPU = the process's CPU time over the same span, which "
              "leaves out waiting for a core on a loaded machine. Preprocessing = building the "
              "cell locators and body trees, once per run since grids move rigidly. "
              "Unhinted = the moved grids assembled again without hints, as a check.", ""]
    header = ["grid", "stage"] + COUNTS + ["s"]
    rows = []
    for stage in ("full", "reassembly"):
        for g in first[stage]["grids"]:
            rows.append([g["name"], stage] + [harness.fmt(g[k]) for k in COUNTS]
                        + [harness.fmt(g["seconds"])])
    lines += ["Per-grid counts (repeat 1; s = time assemble() attributes to the grid's cells):",
              "", harness.markdown_table(header, rows)]
    diffs = result["count_differences"]
    lines.append("Counts identical in every repeat." if not diffs else
                 "Counts differ between repeats: " + "; ".join(diffs))
    lines.append(f"Hinted vs unhinted re-assembly: "
                 f"{first.get('hinted_vs_unhinted_status_differences', '—')} cells differ in status.")
    lines.append("")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--driver", default=str(REPO / "build" / "bench" / "oversea_assembly_bench"),
                   help="the driver binary (default build/bench/oversea_assembly_bench)")
    p.add_argument("--cells", type=int, default=1200000, help="total cells (default 1200000)")
    p.add_argument("--repeat", type=int, default=3, help="runs of the driver (default 3)")
    p.add_argument("--max-orphans", type=int, default=0,
                   help="orphans accepted per assembly; more fail the run (default 0)")
    p.add_argument("--move-cells", type=float, default=0.1,
                   help="translation of each moving body in background cells (default 0.1)")
    p.add_argument("--rotate-deg", type=float, default=0.2,
                   help="rotation of each moving body in degrees (default 0.2)")
    p.add_argument("--sail-junction", action="store_true",
                   help="root the sail in the hull (a junction: orphans today, so raise --max-orphans)")
    p.add_argument("--work", default="/tmp/oversea-bench-assembly",
                   help="directory for the driver's logs (default /tmp/oversea-bench-assembly)")
    p.add_argument("--results", default=str(BENCH / "results"), help="where to write the report")
    p.add_argument("--timeout", type=float, help="seconds allowed per run")
    a = p.parse_args(argv)
    if a.repeat < 1 or a.cells < 1 or a.max_orphans < 0:
        p.error("repeat and cells must be >= 1, max-orphans >= 0")
    if not Path(a.driver).is_file():
        print(f"error: {a.driver} does not exist: build it with "
              f"'ninja -C <build dir> oversea_assembly_bench' or pass --driver", file=sys.stderr)
        return 1

    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    date = datetime.datetime.now().strftime("%Y-%m-%dT%H%M%S")
    print(f"assembly: {a.cells} cells, {a.repeat} repeat(s); logs in {work}", flush=True)
    c = contender(a, work)
    try:
        harness.alternate([c], a.repeat, progress)
    except harness.HarnessError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    keys = [k for k, _ in METRICS]
    result = {"benchmark": "assembly", "date": date, "machine": harness.machine_info(),
              "command": driver_command(a), "repeat": a.repeat, "goals": GOALS,
              "runs": c.runs, "summary": harness.summarize(c.runs, keys),
              "count_differences": count_differences(c.runs)}
    result["goals_met"] = {k: (result["summary"][k]["median"] or float("inf")) <= g
                           for k, g in GOALS.items()}

    harness.write_report(a.results, f"assembly-{date}", result, report_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
