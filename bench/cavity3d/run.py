#!/usr/bin/python3
"""3-D lid-driven cavity: oversea against OpenFOAM's pimpleFoam, side by side.

For each rank count (default 1 and 2) the same case -- unit cube, N^3 uniform
cells, lid y = 1 moving at 1 m/s in +x, Re = 100, BDF2, fixed dt = 0.5 h / U,
S steps of K PIMPLE outer iterations with 2 pressure correctors (see
openfoam_case.py for every setting) -- is run by

* OpenFOAM v1912 pimpleFoam (case from openfoam_case.py; blockMesh and
  decomposePar are run beforehand and not timed), and
* oversea: ``build/oversea run cases/bench/cavity3d.yaml --out DIR --set ...``
  with the overrides of --oversea-set (placeholders {n} {steps} {outer}
  {correctors} {dt} {nu} are filled in).  When the binary or the case file is
  missing, or the run's summary.json says ``"solver": "none..."``, oversea's
  column reads "not available" -- no number is ever made up.

The contenders alternate (OpenFOAM, oversea, OpenFOAM, oversea, ...) --repeat
times.  Reported per code and rank count (median and min-max over repeats):

* wall s: the whole process (mpirun, start-up, mesh read, time loop);
* µs/cell/outer = wall s * 1e6 / (cells * steps * outer iterations);
* loop µs/cell/outer: the same over steps 2..S only, i.e. without start-up
  and first-step set-up (OpenFOAM: between the arrival of the first and the
  last "ExecutionTime =" line of its log; oversea: the summary's
  ``time_loop_wall_s`` if it has one -- which should then cover steps 2..S);
* bytes/cell = peak resident memory summed over ranks / cells (harness.py);
  marginal bytes/cell = (RSS at N^3 - RSS at --baseline-cells^3) / (cell
  difference), which removes the fixed per-rank cost (libraries, MPI);
* p iterations/step: pressure-solver iterations summed over a step (OpenFOAM:
  from the log; oversea: the summary's ``pressure_iterations_per_step``);
* ours/theirs: oversea's median over OpenFOAM's median (time and memory).

Results go to bench/results/cavity3d-<date>.json and .md (and stdout).
"""

from __future__ import annotations

import argparse
import datetime
import json
import shutil
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
BENCH = HERE.parent
REPO = BENCH.parent
sys.path.insert(0, str(BENCH))
sys.path.insert(0, str(HERE))

import harness  # noqa: E402
import openfoam_case as ofc  # noqa: E402

# How the benchmark parameters reach oversea's case file.  The flow solver's
# case schema does not exist yet: whoever writes cases/bench/cavity3d.yaml
# should make these keys valid or pass their own with --oversea-set.
DEFAULT_OVERSEA_SET = [
    "grids.0.generator.cells=[{n},{n},{n}]",
    "time.dt={dt}",
    "time.steps={steps}",
    "solver.outer_iterations={outer}",
    "solver.pressure_correctors={correctors}",
    "output.vtk=false",  # OpenFOAM writes no fields either
]

METRICS = ["wall_s", "us_per_cell_outer", "loop_us_per_cell_outer", "peak_rss_bytes",
           "bytes_per_cell", "p_iterations_per_step"]


def find_key(obj, names):
    """The first value of any key in ``names`` anywhere in a JSON tree, else None."""
    if isinstance(obj, dict):
        for k in names:
            if k in obj and isinstance(obj[k], (int, float)):
                return obj[k]
        for v in obj.values():
            if (r := find_key(v, names)) is not None:
                return r
    elif isinstance(obj, list):
        for v in obj:
            if (r := find_key(v, names)) is not None:
                return r
    return None


def per_cell(case: ofc.CavityCase, wall: float | None, steps: int | None = None) -> float | None:
    steps = case.steps if steps is None else steps
    if wall is None or steps <= 0:
        return None
    return wall * 1e6 / (case.n_cells * steps * case.outer)


# --------------------------------------------------------------------------
# Contenders
# --------------------------------------------------------------------------

def openfoam_contender(case: ofc.CavityCase, env: dict, work: Path, timeout: float | None):
    """Write and mesh the OpenFOAM case; return a harness.Contender running pimpleFoam."""
    root = work / f"openfoam-r{case.ranks}-n{case.cells}"
    ofc.write_case(root, case)
    print(f"OpenFOAM: meshing {case.n_cells} cells for {case.ranks} rank(s) in {root}", flush=True)
    ofc.mesh(root, case, env)

    def run(i):
        log = root / f"log.pimpleFoam.{i}"
        r = harness.run_command(ofc.solver_command(case), name="OpenFOAM", ranks=case.ranks,
                                cwd=root, env=env, log=log, timeout=timeout,
                                marks={"step_end": r"^ExecutionTime = "})
        info = ofc.parse_log(log)
        if info["fatal"] or info["steps"] != case.steps or info["outer_per_step"] != case.outer:
            raise harness.HarnessError(
                f"pimpleFoam log {log}: {info['steps']} steps x {info['outer_per_step']} outer "
                f"(expected {case.steps} x {case.outer}), fatal={info['fatal']}")
        p = info["fields"].get("p", {})
        extra = {"p_iterations_per_step": p.get("per_step"),
                 "p_max_iterations_per_solve": p.get("max_iterations"),
                 "U_iterations_per_step": sum(info["fields"].get(f, {}).get("per_step") or 0
                                              for f in ("Ux", "Uy", "Uz")),
                 # steps 2..S: arrival of the first and last "ExecutionTime =" lines
                 "loop_wall_s": r.between("step_end"),
                 "loop_clock_s_from_log": info.get("loop_wall_s"),
                 "loop_cpu_s_rank0": info.get("loop_cpu_s"),
                 "max_courant": info["max_courant"]}
        return r, extra

    return harness.Contender("OpenFOAM", run, derive=lambda r, x: derive(case, r, x))


def derive(case: ofc.CavityCase, r: harness.RunResult, extra: dict) -> dict:
    loop = extra.get("loop_wall_s")
    return {"us_per_cell_outer": per_cell(case, r.wall_s),
            "loop_us_per_cell_outer": per_cell(case, loop, case.steps - 1) if loop else None,
            "bytes_per_cell": r.peak_rss_bytes / case.n_cells}


def oversea_command(args, case: ofc.CavityCase, out: Path) -> list[str]:
    subs = {"n": case.cells, "steps": case.steps, "outer": case.outer, "correctors": case.correctors,
            "dt": repr(case.time_step), "nu": repr(case.nu)}
    sets = args.oversea_set if args.oversea_set is not None else DEFAULT_OVERSEA_SET
    cmd = [str(args.oversea), "run", str(args.oversea_case), "--out", str(out)]
    for s in sets:
        cmd += ["--set", s.format(**subs)]
    return cmd


def oversea_check(args) -> None:
    """Raise harness.Unavailable unless the binary and the case file exist."""
    if not Path(args.oversea).is_file():
        raise harness.Unavailable(f"not available: {args.oversea} not built")
    if not Path(args.oversea_case).is_file():
        raise harness.Unavailable(f"not available: no flow solver in this build "
                           f"({args.oversea_case} does not exist)")


def oversea_contender(args, case: ofc.CavityCase, work: Path, timeout: float | None):
    """A harness.Contender running oversea; its run raises harness.Unavailable when it cannot."""

    def run(i):
        out = work / f"oversea-r{case.ranks}-n{case.cells}-{i}"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir(parents=True)
        r = harness.run_command(oversea_command(args, case, out), name="oversea", ranks=case.ranks,
                                cwd=REPO, log=out / "stdout.log", timeout=timeout, check=False)
        summary_path = out / "summary.json"
        summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
        solver = str(summary.get("solver", ""))
        if r.returncode != 0:
            raise harness.Unavailable(f"not available: oversea run failed (exit {r.returncode}): "
                               + harness.tail(r.log, 3).replace("\n", " / "))
        if not summary or solver.startswith("none"):
            raise harness.Unavailable(f"not available: no flow solver in this build "
                               f"(summary.json solver: {solver or 'missing'!r})")
        if summary.get("cells_total") not in (None, case.n_cells):
            raise harness.Unavailable(f"not available: oversea ran {summary.get('cells_total')} cells, "
                               f"expected {case.n_cells} (check --oversea-set)")
        extra = {"p_iterations_per_step": find_key(summary, ["pressure_iterations_per_step"]),
                 "loop_wall_s": find_key(summary, ["time_loop_wall_s"]), "summary": str(summary_path)}
        return r, extra

    return harness.Contender("oversea", run, derive=lambda r, x: derive(case, r, x))


def progress(c: harness.Contender, row: dict) -> None:
    """One line per measured run."""
    p = row.get("p_iterations_per_step")
    print(f"  [{row['repeat'] + 1}] {c.name}: {row['wall_s']:.2f} s, "
          f"{row['us_per_cell_outer']:.3g} µs/cell/outer, {row['bytes_per_cell']:.0f} B/cell, "
          f"p it/step {'—' if p is None else f'{p:.1f}'}, load {row['load_before']:.2f}", flush=True)


def baseline_rss(contender: harness.Contender) -> int | None:
    """Peak RSS (sum over ranks) of one run of ``contender``, or None if it fails."""
    try:
        res, _ = contender.run(0)
        return res.peak_rss_bytes
    except (harness.Unavailable, harness.HarnessError, ofc.OpenFOAMError) as e:
        print(f"  memory baseline of {contender.name}: {e}", flush=True)
        return None


# --------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------

def report_markdown(result: dict) -> str:
    case = result["case"]
    m = result["machine"]
    lines = [f"# 3-D lid-driven cavity, {case['cells_per_edge']}³ = {case['cells']} cells — "
             f"{result['date']}", "",
             f"{case['steps']} steps × {case['outer_iterations']} outer iterations × "
             f"{case['pressure_correctors']} pressure correctors, dt = {case['dt']:g} s "
             f"(lid Courant {case['courant_lid']:g}), Re = {case['re']:g}, lid {case['lid']}, "
             f"BDF2, {case['convection']}; OpenFOAM p solver {case['p_solver']} "
             f"(tol {case['tolerance']:g}, relTol {case['rel_tol']:g}). {result['repeat']} repeat(s), "
             f"alternating. Machine: {m['nproc']} cores, {m['cpu']}, {m['memory']}; "
             f"load at start {m['loadavg_at_start'][0]:.2f}. OpenFOAM {result['openfoam_version']}.", ""]
    header = ["ranks", "code", "wall s median (min–max)", "spread", "µs/cell/outer",
              "loop µs/cell/outer", "peak RSS MiB (Σ ranks)", "bytes/cell", "marginal bytes/cell",
              "p iterations/step", "time ours/theirs", "memory ours/theirs"]
    rows = []
    for block in result["runs"]:
        for name in ("OpenFOAM", "oversea"):
            c = block["contenders"][name]
            if c.get("not_available"):
                rows.append([block["ranks"], name, c["not_available"]] + [""] * (len(header) - 3))
                continue
            s = c["summary"]
            rss = s["peak_rss_bytes"]["median"]
            rows.append([block["ranks"], name, harness.fmt_stat(s["wall_s"]),
                         harness.fmt(s["wall_s"]["spread"], 2),
                         harness.fmt_stat(s["us_per_cell_outer"]),
                         harness.fmt(s["loop_us_per_cell_outer"]["median"]),
                         harness.fmt(rss / 2**20 if rss else None),
                         harness.fmt(s["bytes_per_cell"]["median"]),
                         harness.fmt(c.get("marginal_bytes_per_cell")),
                         harness.fmt(s["p_iterations_per_step"]["median"]),
                         harness.fmt(block.get("ratio_time")) if name == "oversea" else "",
                         harness.fmt(block.get("ratio_memory")) if name == "oversea" else ""])
    lines.append(harness.markdown_table(header, rows))
    lines += ["Wall time is the whole process (start-up and mesh read included); µs/cell/outer = "
              "wall × 10⁶ / (cells × steps × outer). Loop = steps 2..S only "
              "(OpenFOAM: arrival times of its per-step log lines). Memory = peak RSS per rank summed "
              "over ranks (an upper bound; includes each rank's shared libraries); marginal = "
              + (f"(RSS − RSS of a {result['baseline_cells']}³ run) / cell difference"
                 if result.get("baseline_cells") else "not measured (--baseline-cells 0)")
              + ". Ratios are medians, oversea / OpenFOAM.", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ofc.add_case_arguments(p)
    p.add_argument("--ranks", default="1,2", help="comma-separated rank counts (default 1,2)")
    p.add_argument("--repeat", type=int, default=3, help="runs per code and rank count (default 3)")
    p.add_argument("--baseline-cells", type=int, default=8,
                   help="cells per edge of the small run for marginal bytes/cell (0: skip; default 8)")
    p.add_argument("--oversea", default=str(REPO / "build" / "oversea"), help="oversea binary")
    p.add_argument("--oversea-case", default=str(REPO / "cases" / "bench" / "cavity3d.yaml"),
                   help="oversea case file (default cases/bench/cavity3d.yaml)")
    p.add_argument("--oversea-set", action="append", metavar="KEY=VALUE",
                   help="--set override for oversea, repeatable, with placeholders {n} {steps} {outer} "
                        "{correctors} {dt} {nu}; replaces the defaults: " + " ".join(DEFAULT_OVERSEA_SET))
    p.add_argument("--work", default="/tmp/oversea-bench-cavity3d",
                   help="scratch directory for cases and logs (default /tmp/oversea-bench-cavity3d)")
    p.add_argument("--results", default=str(BENCH / "results"), help="where to write the report")
    p.add_argument("--timeout", type=float, help="seconds allowed per run")
    a = p.parse_args(argv)
    try:
        ranks = [int(r) for r in a.ranks.split(",") if r.strip()]
    except ValueError:
        p.error("--ranks: comma-separated integers, e.g. 1,2")
    if any(r < 1 for r in ranks) or a.repeat < 1 or a.cells < 2 or a.steps < 1 or a.outer < 1:
        p.error("ranks, repeat, steps and outer must be >= 1, cells >= 2")

    try:
        env = ofc.openfoam_env()
    except ofc.OpenFOAMError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    date = datetime.datetime.now().strftime("%Y-%m-%dT%H%M%S")
    base_case = ofc.case_from_args(a, 1)
    result = {"benchmark": "cavity3d", "date": date, "machine": harness.machine_info(),
              "openfoam_version": ofc.version(env), "case": base_case.describe(),
              "repeat": a.repeat, "baseline_cells": a.baseline_cells or None,
              "oversea_command": oversea_command(a, base_case, Path("OUT")), "runs": []}
    print(f"cavity3d: {base_case.n_cells} cells, {a.steps} steps x {a.outer} outer, dt {base_case.time_step:g}, "
          f"ranks {ranks}, {a.repeat} repeat(s); work dir {work}", flush=True)
    try:
        oversea_check(a)
        oversea_reason = None
    except harness.Unavailable as e:
        oversea_reason = str(e)
    try:
        for r in ranks:
            case = ofc.case_from_args(a, r)
            print(f"--- {r} rank(s)", flush=True)
            foam = openfoam_contender(case, env, work, a.timeout)
            ours = oversea_contender(a, case, work, a.timeout)
            ours.unavailable = oversea_reason
            harness.alternate([foam, ours], a.repeat, progress)
            block = {"ranks": r, "contenders": {}}
            for c in (foam, ours):
                block["contenders"][c.name] = (
                    {"not_available": c.unavailable, "runs": c.runs} if c.unavailable else
                    {"runs": c.runs, "summary": harness.summarize(c.runs, METRICS)})
            if a.baseline_cells and a.baseline_cells < a.cells:
                print(f"  memory baseline at {a.baseline_cells}^3", flush=True)
                small = ofc.case_from_args(a, r)
                small.cells = a.baseline_cells
                small.dt = case.time_step  # the footprint is what matters here
                makers = {"OpenFOAM": lambda: openfoam_contender(small, env, work, a.timeout),
                          "oversea": lambda: oversea_contender(a, small, work, a.timeout)}
                for c in (foam, ours):
                    entry = block["contenders"][c.name]
                    if c.unavailable:
                        continue
                    rss0 = baseline_rss(makers[c.name]())
                    entry["baseline_rss_bytes"] = rss0
                    med = entry["summary"]["peak_rss_bytes"]["median"]
                    if rss0 is not None and med is not None:
                        entry["marginal_bytes_per_cell"] = (med - rss0) / (case.n_cells - small.n_cells)
            cf, co = block["contenders"]["OpenFOAM"], block["contenders"]["oversea"]
            if "summary" in cf and "summary" in co:
                def ratio(k):
                    x, y = co["summary"][k]["median"], cf["summary"][k]["median"]
                    return x / y if x is not None and y else None
                block["ratio_time"] = ratio("wall_s")
                block["ratio_memory"] = ratio("peak_rss_bytes")
            result["runs"].append(block)
    except (harness.HarnessError, ofc.OpenFOAMError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1

    harness.write_report(a.results, f"cavity3d-{date}", result, report_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
