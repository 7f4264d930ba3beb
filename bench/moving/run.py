#!/usr/bin/python3
"""Cost of a moving 3-D overset step (issue 5): flow, assembly, grid motion, bodies.

Runs ``oversea run cases/bench/moving-sphere.yaml`` (a sphere on its O-grid
moving over a Cartesian background, about 0.6 M cells) --repeat times on
--ranks ranks and reports the split of one step that the run measures
itself (summary.json ``flow.step_cost``): the flow's outer iterations, the
overset assembly where the grids now are, moving the grids (swept volumes,
geometry, the systems' matrices rebuilt with the new receptor rows) and the
bodies' predictors and correctors.  The goal of issue 5 is assembly <= 10 %
of a step.  The fractions are ratios within one run, so the machine's load
scales all parts alike; the wall times are reported beside them with their
spread over the repeats.

Results go to bench/results/moving-<date>.json and .md (and stdout).
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
BENCH = HERE.parent
REPO = BENCH.parent
sys.path.insert(0, str(BENCH))

import harness  # noqa: E402

GOAL_ASSEMBLY_FRACTION = 0.10
PARTS = ["total_s", "flow_s", "assembly_s", "grid_motion_s", "bodies_s", "assembly_fraction"]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--oversea", default=str(REPO / "build" / "oversea"))
    p.add_argument("--case", default=str(REPO / "cases" / "bench" / "moving-sphere.yaml"))
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--steps", type=int, default=5)
    p.add_argument("--set", action="append", default=[], help="extra --set for the case")
    p.add_argument("--results", default=str(BENCH / "results"))
    args = p.parse_args(argv)

    runs = []
    with tempfile.TemporaryDirectory(prefix="bench-moving-") as tmp:
        for k in range(args.repeat):
            out = Path(tmp) / f"run{k}"
            cmd = [args.oversea, "run", args.case, "--out", str(out),
                   "--set", f"time.steps={args.steps}"]
            for s in args.set:
                cmd += ["--set", s]
            r = harness.run_command(cmd, name="oversea", ranks=args.ranks)
            summary = json.loads((out / "summary.json").read_text())
            row = dict(summary["flow"]["step_cost"])
            row["cells"] = summary["cells_total"]
            row["wall_s"] = r.wall_s
            row["peak_rss_gib"] = r.peak_rss_bytes / 2**30
            runs.append(row)
            print(f"run {k + 1}/{args.repeat}: " +
                  ", ".join(f"{key} {row[key]:.4g}" for key in PARTS))
    summary = harness.summarize(runs, PARTS + ["wall_s", "peak_rss_gib"])
    fraction = summary["assembly_fraction"]["median"]
    data = {"benchmark": "moving overset step", "case": args.case, "ranks": args.ranks,
            "steps": args.steps, "cells": runs[0]["cells"], "machine": harness.machine_info(),
            "runs": runs, "summary": summary,
            "goal_assembly_fraction": GOAL_ASSEMBLY_FRACTION,
            "meets_goal": fraction is not None and fraction <= GOAL_ASSEMBLY_FRACTION}
    rows = [[key, harness.fmt_stat(summary[key])] for key in PARTS + ["wall_s", "peak_rss_gib"]]
    md = (f"# Moving overset step, {runs[0]['cells']} cells, {args.ranks} ranks, "
          f"{args.steps} steps x {args.repeat}\n\n" +
          harness.markdown_table(["per step", "median (min-max, spread)"], rows) +
          f"\nassembly fraction {fraction:.3f} against the goal {GOAL_ASSEMBLY_FRACTION}: "
          f"{'met' if data['meets_goal'] else 'MISSED'}\n")
    harness.write_report(args.results, f"moving-{datetime.date.today()}", data, md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
