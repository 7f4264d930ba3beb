#!/usr/bin/python3
"""TMR flat plate with k-omega SST: the cost of SST against oversea's laminar solver and against OpenFOAM.

Issue 6 ("Performance"): cost per outer iteration with SST against the
laminar solver on the same mesh (goal <= 1.4x), and against OpenFOAM's
solver with kOmegaSST on the same mesh, side by side.  The case is
``cases/verification/flat-plate-sst.yaml`` (96 x 80 = 7 680 cells, steady
SIMPLE); three contenders alternate run by run (A B C A B C ..., --repeat
times, default 3), each for the same number of iterations (--iterations,
default 300):

* ``oversea laminar``: ``oversea run <case> --set time.steps=N --set
  "turbulence={model: laminar}" --set output.vtk=false`` -- the same mesh,
  boundary conditions and SIMPLE settings with the turbulence model off;
* ``oversea SST``: the same without the laminar override;
* ``OpenFOAM``: simpleFoam with kOmegaSST on oversea's very nodes
  (openfoam_case.py writes the polyMesh from ``oversea mesh``'s grid and
  checks them), endTime N, no output.

Then, unless --converged-iterations is 0, converged runs, once each and not
alternated: OpenFOAM for 3000 iterations with the wallShearStress function
object at the end, with omega on the plate both ways (--converged-omega-walls:
omegaWallFunction, and oversea's own Menter value, fixedValue
60 nu / (beta1 dy^2), which is all that separates the two codes' wall
treatments), and oversea with the case file as it stands (time.steps 3000,
tolerance 1e-7); Cf at x = 0.97008 and the plate's friction C_D of each
against TMR's CFL3D answers.  The timing runs use --omega-wall
(omegaWallFunction by default); the choice does not change the cost.

Reported per contender (median and min-max over the repeats):

* wall s: the whole process (start-up, mesh reading, wall distance, the loop);
* ms/iteration and µs/cell/iteration of the whole run (wall / N);
* loop µs/cell/iteration: the iterations alone -- oversea's own
  ``flow.us_per_cell_per_outer_iteration`` (its ``time_loop_wall_s`` over
  cells x N); for OpenFOAM the time between the arrival of its first and
  last ``ExecutionTime =`` lines (harness marks) over cells x (N - 1), and its
  CPU time over the same iterations from the ExecutionTime values;
* peak RSS (harness.py rss-wrap, the kernel's high-water mark);
* pressure iterations per iteration;
* ratios of medians: SST / laminar (loop and whole run; the goal is <= 1.4)
  and oversea SST / OpenFOAM.

Results go to bench/results/flat-plate-sst-<date>.json and .md (and stdout).

Example::

    /usr/bin/python3 bench/flat-plate-sst/run.py --iterations 50 --repeat 1 --converged-iterations 0   # quick check
    /usr/bin/python3 bench/flat-plate-sst/run.py                                                       # 3 x 300, + converged
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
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

GOAL_SST_OVER_LAMINAR = 1.4
# oversea's own converged figures on this grid, as quoted in issue 6's work
# (measured before this benchmark; the converged run below measures them again).
OVERSEA_QUOTED = {"cf_at_0p97": 0.0026763, "cd_plate": 0.00283818}
OVERSEA_STEP = r"^step \d+ t "
OPENFOAM_STEP = r"^ExecutionTime = "
METRICS = ["wall_s", "ms_per_iteration", "us_per_cell_iteration", "loop_us_per_cell_iteration",
           "loop_cpu_us_per_cell_iteration", "peak_rss_bytes", "bytes_per_cell",
           "p_iterations_per_iteration"]
LAMINAR, SST, FOAM = "oversea laminar", "oversea SST", "OpenFOAM simpleFoam kOmegaSST"


def derive(cells: int, n: int, r: harness.RunResult, extra: dict) -> dict:
    return {"ms_per_iteration": r.wall_s * 1e3 / n,
            "us_per_cell_iteration": r.wall_s * 1e6 / (cells * n),
            "bytes_per_cell": r.peak_rss_bytes / cells}


# --------------------------------------------------------------------------
# Contenders
# --------------------------------------------------------------------------

def oversea_command(args, out: Path, steps: int | None, laminar: bool) -> list[str]:
    cmd = [str(args.oversea), "run", str(args.oversea_case), "--out", str(out),
           "--set", "output.vtk=false"]
    if steps is not None:
        cmd += ["--set", f"time.steps={steps}"]
    if laminar:
        cmd += ["--set", "turbulence={model: laminar}"]
    return cmd


def run_oversea(args, out: Path, steps: int | None, laminar: bool, cells: int,
                expect_steps: bool = True) -> tuple[harness.RunResult, dict]:
    """One oversea run; raises harness.Unavailable with its error when it fails."""
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    r = harness.run_command(oversea_command(args, out, steps, laminar), name="oversea", cwd=REPO,
                            log=out / "stdout.log", timeout=args.timeout, check=False,
                            marks={"step": OVERSEA_STEP})
    summary_path = out / "summary.json"
    summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
    if r.returncode != 0:
        text = Path(r.log).read_text(errors="replace")
        reason = next((l for l in text.splitlines() if l.startswith("error")), None)
        raise harness.Unavailable(f"not available: oversea run failed (exit {r.returncode}): "
                                  + (reason or harness.tail(r.log, 3).replace("\n", " / ")))
    flow = summary.get("flow", {})
    if summary.get("cells_total") != cells or (expect_steps and flow.get("steps") != steps):
        raise harness.Unavailable(f"not available: oversea ran {summary.get('cells_total')} cells x "
                                  f"{flow.get('steps')} iterations, expected {cells} x {steps}")
    p_it = flow.get("pressure_iterations_per_step")
    extra = {"loop_us_per_cell_iteration": flow.get("us_per_cell_per_outer_iteration"),
             "time_loop_wall_s": flow.get("time_loop_wall_s"),
             "p_iterations_per_iteration": p_it,
             "iterations": flow.get("steps"), "converged": flow.get("converged"),
             "final_residuals": {k[len("final_residual_"):]: v for k, v in flow.items()
                                 if k.startswith("final_residual_")},
             "cf_at_0p97": flow.get("cf_at_0p97"), "cd_plate": flow.get("cd_plate"),
             "y_plus_at_station": flow.get("y_plus_at_station"),
             "summary": str(summary_path), "out": str(out)}
    return r, extra


def oversea_contender(args, name: str, laminar: bool, cells: int, work: Path) -> harness.Contender:
    tag = "laminar" if laminar else "sst"

    def run(i):
        if not Path(args.oversea).is_file():
            raise harness.Unavailable(f"not available: {args.oversea} not built")
        return run_oversea(args, work / f"oversea-{tag}-{i}", args.iterations, laminar, cells)

    return harness.Contender(name, run, derive=lambda r, x: derive(cells, args.iterations, r, x))


def run_openfoam(root: Path, env: dict, n: int, cells: int, log: Path, timeout) -> tuple[harness.RunResult, dict]:
    r = harness.run_command(ofc.solver_command(), name="simpleFoam", cwd=root, env=env, log=log,
                            timeout=timeout, marks={"step_end": OPENFOAM_STEP})
    info = ofc.parse_log(log)
    if info["fatal"] or info["steps"] != n:
        raise harness.HarnessError(f"simpleFoam log {log}: {info['steps']} iterations "
                                   f"(expected {n}), fatal={info['fatal']}")
    loop = r.between("step_end")
    cpu = info.get("loop_cpu_s")
    fields = info["fields"]
    extra = {"loop_wall_s": loop,
             "loop_us_per_cell_iteration": loop * 1e6 / (cells * (n - 1)) if loop else None,
             "cpu_s_rank0": info.get("last_exec_s"),
             "loop_cpu_us_per_cell_iteration": cpu * 1e6 / (cells * (n - 1)) if cpu else None,
             "p_iterations_per_iteration": fields.get("p", {}).get("per_step"),
             "iterations_per_iteration": {k: v.get("per_step") for k, v in fields.items()},
             "initial_residuals": ofc.last_initial_residuals(log),
             "case_dir": str(root)}
    return r, extra


def openfoam_contender(args, env: dict, grid: ofc.PlateGrid, work: Path) -> tuple[harness.Contender, dict]:
    case = ofc.PlateCase(iterations=args.iterations, omega_wall=args.omega_wall)
    root = work / f"openfoam-n{args.iterations}"
    ofc.write_case(root, case, grid)
    facts = ofc.check_mesh(root, grid, env)
    print(f"OpenFOAM: case in {root}; mesh check {facts}", flush=True)

    def run(i):
        return run_openfoam(root, env, args.iterations, grid.n_cells,
                            root / f"log.simpleFoam.{i}", args.timeout)

    c = harness.Contender(FOAM, run, derive=lambda r, x: derive(grid.n_cells, args.iterations, r, x))
    return c, {"case": case.describe(), "mesh_check": facts, "case_dir": str(root)}


def progress(c: harness.Contender, row: dict) -> None:
    loop = row.get("loop_us_per_cell_iteration")
    p = row.get("p_iterations_per_iteration")
    print(f"  [{row['repeat'] + 1}] {c.name}: {row['wall_s']:.2f} s, "
          f"{row['us_per_cell_iteration']:.3g} µs/cell/it (loop {'—' if loop is None else f'{loop:.3g}'}), "
          f"{row['peak_rss_bytes'] / 2**20:.0f} MiB, p it/it {'—' if p is None else f'{p:.1f}'}, "
          f"load {row['load_before']:.2f}", flush=True)


def block_entry(c: harness.Contender) -> dict:
    return harness.contender_entry(c, METRICS)


def ratio(contenders: dict, a: str, b: str, key: str):
    x, y = contenders.get(a, {}), contenders.get(b, {})
    if "summary" not in x or "summary" not in y:
        return None
    u, v = x["summary"][key]["median"], y["summary"][key]["median"]
    return u / v if u is not None and v else None


# --------------------------------------------------------------------------
# Converged runs
# --------------------------------------------------------------------------

def converged(args, env: dict, grid: ofc.PlateGrid, work: Path) -> dict:
    n = args.converged_iterations
    walls = [w for w in args.converged_omega_walls.split(",") if w]
    out = {"iterations_openfoam": n, "codes": {}}
    print(f"--- converged runs: OpenFOAM {n} iterations (omega on the plate: {', '.join(walls)}), "
          "oversea the case file as is", flush=True)
    for wall in walls:
        name = f"OpenFOAM omega {wall}"
        case = ofc.PlateCase(iterations=n, wall_shear=True, omega_wall=wall)
        root = work / f"openfoam-converged-{wall}-n{n}"
        try:
            ofc.write_case(root, case, grid)
            ofc.check_mesh(root, grid, env)
            r, extra = run_openfoam(root, env, n, grid.n_cells, root / "log.simpleFoam", args.timeout)
            extra["friction"] = ofc.plate_friction(root, case, grid)
            out["codes"][name] = {"run": {**r.as_dict(), **extra}, "case": case.describe()}
            f = extra["friction"]
            print(f"  {name}: {r.wall_s:.1f} s, Cf({case.station}) = {f['cf_nearest_face']:.6g} "
                  f"(nearest face, x = {f['nearest_face_centre']:.5f}; interpolated "
                  f"{f['cf_interpolated']:.6g}), plate C_D = {f['cd_plate']:.6g}", flush=True)
        except (harness.HarnessError, ofc.OpenFOAMError, ValueError) as e:
            out["codes"][name] = {"not_available": f"not available: {e}"}
            print(f"  {name}: {e}", flush=True)
    if args.oversea_converged:
        try:
            r, extra = run_oversea(args, work / "oversea-sst-converged", None, False, grid.n_cells,
                                   expect_steps=False)
            out["codes"]["oversea"] = {"run": {**r.as_dict(), **extra}}
            print(f"  oversea: {r.wall_s:.1f} s, {extra['iterations']} iterations (converged "
                  f"{extra['converged']}), Cf = {extra['cf_at_0p97']:.6g}, C_D = "
                  f"{extra['cd_plate']:.6g}", flush=True)
        except harness.Unavailable as e:
            out["codes"]["oversea"] = {"not_available": str(e)}
            print(f"  oversea: {e}", flush=True)
    out["oversea_quoted"] = OVERSEA_QUOTED
    out["reference"] = reference(args)
    return out


def reference(args) -> dict:
    """TMR's CFL3D SST answers, from the case file's verification section."""
    ref = {"cf_at_0p97": 0.00269085, "cd_plate": 0.00285332,
           "source": "NASA TMR, CFL3D SST on the 545x385 grid (cases/verification/flat-plate-sst.yaml)"}
    try:
        text = Path(args.oversea_case).read_text()
        for key, name in (("reference_cf", "cf_at_0p97"), ("reference_cd", "cd_plate")):
            for line in text.splitlines():
                if line.strip().startswith(key + ":"):
                    ref[name] = float(line.split(":", 1)[1])
    except (OSError, ValueError):
        pass
    return ref


# --------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------

def report_markdown(result: dict) -> str:
    m, g = result["machine"], result["grid"]
    lines = [f"# TMR flat plate, k-omega SST, {g['n_cells']} cells — {result['date']}", "",
             f"`{result['oversea_case']}`: {g['cells'][0]} × {g['cells'][1]} cells (first cell "
             f"{g['first_cell_height']:.4g} m), steady SIMPLE, {result['iterations']} iterations per "
             f"run, {result['repeat']} alternating repeat(s), 1 rank. OpenFOAM {result['openfoam_version']} "
             f"simpleFoam on oversea's nodes (polyMesh written from `oversea mesh`; points identical: "
             f"{result['openfoam'].get('mesh_check', {}).get('points_identical')}). Machine: "
             f"{m['nproc']} cores, {m['cpu']}, {m['memory']}; load average at start "
             f"{m['loadavg_at_start'][0]:.2f}.", "",
             "## Cost per iteration", ""]
    header = ["contender", "wall s median (min–max)", "ms/iteration", "µs/cell/iteration (whole run)",
              "loop µs/cell/iteration", "loop CPU µs/cell/iteration", "peak RSS MiB", "bytes/cell",
              "p iterations/iteration"]
    rows = []
    for name in (LAMINAR, SST, FOAM):
        c = result["contenders"].get(name, {})
        if c.get("not_available"):
            rows.append([name, c["not_available"]] + [""] * (len(header) - 2))
            continue
        s = c["summary"]
        rss = s["peak_rss_bytes"]["median"]
        rows.append([name, harness.fmt_stat(s["wall_s"]), harness.fmt_stat(s["ms_per_iteration"]),
                     harness.fmt_stat(s["us_per_cell_iteration"]),
                     harness.fmt_stat(s["loop_us_per_cell_iteration"]),
                     harness.fmt_stat(s["loop_cpu_us_per_cell_iteration"]),
                     harness.fmt(rss / 2**20 if rss else None), harness.fmt(s["bytes_per_cell"]["median"]),
                     harness.fmt(s["p_iterations_per_iteration"]["median"])])
    lines.append(harness.markdown_table(header, rows))
    r = result["ratios"]
    goal = r.get("sst_over_laminar_loop")
    verdict = "—" if goal is None else ("meets" if goal <= GOAL_SST_OVER_LAMINAR else "misses")
    lines += [harness.markdown_table(
        ["ratio (medians)", "loop", "whole run"],
        [["oversea SST / oversea laminar (goal ≤ 1.4)", harness.fmt(r.get("sst_over_laminar_loop")),
          harness.fmt(r.get("sst_over_laminar_wall"))],
         ["oversea SST / OpenFOAM", harness.fmt(r.get("sst_over_openfoam_loop")),
          harness.fmt(r.get("sst_over_openfoam_wall"))],
         ["oversea laminar / OpenFOAM (SST)", harness.fmt(r.get("laminar_over_openfoam_loop")),
          harness.fmt(r.get("laminar_over_openfoam_wall"))]]),
        f"SST / laminar: {verdict} the goal of {GOAL_SST_OVER_LAMINAR} in the loop.", "",
        "Loop: oversea's `flow.us_per_cell_per_outer_iteration` (its time loop over cells × "
        "iterations); OpenFOAM's first to last `ExecutionTime` line (iterations 2..N), CPU from the "
        "same lines' ExecutionTime. Whole run: wall / (cells × iterations), start-up included. "
        "Memory: the process's peak RSS. oversea makes two pressure solves per SIMPLE iteration "
        "(its default `pressure_correctors: 2`), simpleFoam one.", ""]
    cv = result.get("converged")
    if cv:
        ref = cv["reference"]
        lines += ["## Converged skin friction", "",
                  harness.markdown_table(
                      ["code", "iterations", "wall s", "Cf(0.97008)", "vs TMR", "plate C_D", "vs TMR",
                       "y+ there", "residuals at the end"],
                      converged_rows(cv, ref)),
                  f"TMR reference ({ref['source']}): Cf = {ref['cf_at_0p97']}, C_D = {ref['cd_plate']}. "
                  "Cf is taken on the plate face whose centre is nearest x = 0.97008 (oversea's "
                  "rule; OpenFOAM's value interpolated between face centres is given in brackets); "
                  "C_D = friction force / (½ U² × 2 m × span). OpenFOAM's from its wallShearStress "
                  "function object at the last iteration; its residuals are each field's initial "
                  "residual at the last iteration. The two OpenFOAM rows differ only in ω on the "
                  "plate: omegaWallFunction puts 6ν/(β₁y²) in the wall cell (y its centre's "
                  "distance), oversea (Menter) fixes 60ν/(β₁Δy²) on the face.", ""]
    return "\n".join(lines)


def converged_rows(cv: dict, ref: dict) -> list[list[str]]:
    rows = []

    def rel(v, r):
        return f"{100 * (v / r - 1):+.2f} %" if v is not None and r else "—"
    for name, entry in cv["codes"].items():
        if not name.startswith("OpenFOAM"):
            continue
        wall = name.split()[-1]
        label = ("OpenFOAM, ω omegaWallFunction" if wall == "wallFunction"
                 else "OpenFOAM, ω fixedValue 60ν/(β₁Δy²) (oversea's)")
        if entry.get("not_available"):
            rows.append([label, entry["not_available"]] + [""] * 7)
            continue
        run, f = entry["run"], entry["run"]["friction"]
        res = ", ".join(f"{k} {harness.fmt(v, 2)}" for k, v in run["initial_residuals"].items())
        rows.append([label, cv["iterations_openfoam"], harness.fmt(run["wall_s"]),
                     f"{f['cf_nearest_face']:.6g} ({f['cf_interpolated']:.6g})",
                     rel(f["cf_nearest_face"], ref["cf_at_0p97"]), f"{f['cd_plate']:.6g}",
                     rel(f["cd_plate"], ref["cd_plate"]), harness.fmt(f["y_plus_at_station"]),
                     f"initial: {res}"])
    ours = cv["codes"].get("oversea", {})
    if ours.get("not_available"):
        rows.append(["oversea SST", ours["not_available"]] + [""] * 7)
    elif ours:
        run = ours["run"]
        res = ", ".join(f"{k} {harness.fmt(v, 2)}" for k, v in run["final_residuals"].items())
        rows.append(["oversea SST", f"{run['iterations']} (converged: {run['converged']})",
                     harness.fmt(run["wall_s"]), f"{run['cf_at_0p97']:.6g}",
                     rel(run["cf_at_0p97"], ref["cf_at_0p97"]), f"{run['cd_plate']:.6g}",
                     rel(run["cd_plate"], ref["cd_plate"]), harness.fmt(run["y_plus_at_station"]),
                     f"normalised: {res}"])
    q = cv["oversea_quoted"]
    rows.append(["oversea SST (quoted, earlier run)", "", "", f"{q['cf_at_0p97']:.6g}",
                 rel(q["cf_at_0p97"], ref["cf_at_0p97"]), f"{q['cd_plate']:.6g}",
                 rel(q["cd_plate"], ref["cd_plate"]), "", ""])
    return rows


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ofc.add_case_arguments(p)
    p.add_argument("--iterations", type=int, default=300, help="SIMPLE iterations per timing run (default 300)")
    p.add_argument("--repeat", type=int, default=3, help="alternating repeats per contender (default 3)")
    p.add_argument("--converged-iterations", type=int, default=3000,
                   help="iterations of the converged OpenFOAM runs (default 3000; 0: no converged runs)")
    p.add_argument("--converged-omega-walls", default="wallFunction,fixed",
                   help="omega plate conditions of the converged OpenFOAM runs, comma-separated "
                        "(default both: omegaWallFunction and oversea's fixedValue)")
    p.add_argument("--no-oversea-converged", dest="oversea_converged", action="store_false",
                   help="skip oversea's converged run (the case file as is) beside OpenFOAM's")
    p.add_argument("--timeout", type=float, default=1800, help="seconds per run before it is killed")
    p.add_argument("--work", default="/tmp/oversea-bench-flat-plate-sst",
                   help="scratch directory for cases and logs")
    p.add_argument("--results", default=str(BENCH / "results"), help="where the report goes")
    a = p.parse_args(argv)
    if a.iterations < 2:
        p.error("--iterations must be at least 2 (the loop is timed from the first iteration's end)")
    if any(w not in ("wallFunction", "fixed") for w in a.converged_omega_walls.split(",") if w):
        p.error("--converged-omega-walls takes wallFunction and/or fixed")
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    try:
        grid = ofc.read_oversea_grid(a.oversea, a.oversea_case, out=work / "oversea-mesh")
        env = ofc.openfoam_env()
    except ofc.OpenFOAMError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    machine = harness.machine_info()
    date = datetime.datetime.now().strftime("%Y-%m-%dT%H%M%S")
    print(f"flat plate SST: {grid.n_cells} cells, {a.iterations} iterations, {a.repeat} repeat(s); "
          f"OpenFOAM {ofc.version(env)}; load {machine['loadavg_at_start'][0]:.2f}", flush=True)
    try:
        foam, foam_facts = openfoam_contender(a, env, grid, work)
    except ofc.OpenFOAMError as e:
        foam = harness.Contender(FOAM, lambda i: None, unavailable=f"not available: {e}")
        foam_facts = {}
        print(f"OpenFOAM: {e}", flush=True)
    contenders = [oversea_contender(a, LAMINAR, True, grid.n_cells, work),
                  oversea_contender(a, SST, False, grid.n_cells, work), foam]
    try:
        harness.alternate(contenders, a.repeat, progress)
    except harness.HarnessError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    blocks = {c.name: block_entry(c) for c in contenders}
    ratios = {}
    for key, suffix in (("loop_us_per_cell_iteration", "loop"), ("wall_s", "wall")):
        ratios[f"sst_over_laminar_{suffix}"] = ratio(blocks, SST, LAMINAR, key)
        ratios[f"sst_over_openfoam_{suffix}"] = ratio(blocks, SST, FOAM, key)
        ratios[f"laminar_over_openfoam_{suffix}"] = ratio(blocks, LAMINAR, FOAM, key)
    result = {"benchmark": "flat-plate-sst", "date": date, "machine": machine,
              "openfoam_version": ofc.version(env), "oversea": str(a.oversea),
              "oversea_case": str(Path(a.oversea_case).resolve().relative_to(REPO))
              if Path(a.oversea_case).resolve().is_relative_to(REPO) else str(a.oversea_case),
              "iterations": a.iterations, "repeat": a.repeat, "ranks": 1, "grid": grid.describe(),
              "openfoam": foam_facts, "contenders": blocks, "ratios": ratios,
              "goal_sst_over_laminar": GOAL_SST_OVER_LAMINAR}
    if a.converged_iterations > 0:
        result["converged"] = converged(a, env, grid, work)
    result["machine"]["loadavg_at_end"] = list(os.getloadavg())
    harness.write_report(a.results, f"flat-plate-sst-{date}", result, report_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
