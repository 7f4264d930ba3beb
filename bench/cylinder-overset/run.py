#!/usr/bin/python3
"""Overset cylinder at Re = 100: oversea against OpenFOAM's overPimpleDyMFoam, side by side.

The laminar overset cylinder of ../../../shared/PEER-BASELINE.md -- an O-grid
of 128 x 40 cells about the cylinder over a 220 x 110 background stretched
outside a uniform 0.08 D core, 29 320 cells in all, one cell in z; BDF2,
dt = 0.02, 1 outer iteration, 2 pressure correctors, momentum predictor,
linear-upwind -- run by

* OpenFOAM v1912 overPimpleDyMFoam on the case openfoam_case.py writes (the
  same points, to round-off: the script checks blockMesh's points against
  oversea's distributions), inverseDistance stencil, in two variants:
  ``static`` (the stencil built once: no motion solver; the primary
  baseline) and ``shipped`` (a motion solver with zero displacement, as the
  tutorials ship it: the stencil is rebuilt every step);
* oversea: ``oversea run cases/bench/cylinder-overset-peer.yaml --out DIR
  --set time.steps=S --set time.dt=DT`` (plus --oversea-set overrides).

Two modes (``--mode``; ``all`` does both, timing first):

* ``timing`` (default): S = --steps (300) steps on each rank count of
  --ranks (1,2); OpenFOAM static and oversea alternate --repeat times
  (A B A B ...), then OpenFOAM shipped runs --shipped-repeat times (0: not
  measured).  A contender that cannot run (oversea refusing 2 ranks, say)
  reads "not available: <reason>", never a number;
* ``physics``: one long run of each code on one rank (--physics-steps 4800,
  i.e. t = 96 s), OpenFOAM with the static stencil, one after the other;
  mean Cd, Cl amplitude and St over the whole shedding periods after
  t = --analysis-start (42 s, the peer's window t = 42-96) by oversea's
  rules (src/sim/CylinderMetrics.cpp, repeated in openfoam_case.py) from
  OpenFOAM's forceCoeffs and from oversea's summary.json (and, as a check,
  from its history.csv by the same Python code), against the references of
  ../../../shared/reference/cylinder_unbounded.json and the peer's numbers.

Symmetry breaking differs by default: OpenFOAM spins the cylinder for t < 5 s
as the peer did (--kick spin), oversea starts from its initial vortex
(flow.initial_vortex); --kick vortex gives OpenFOAM the same initial vortex.

Reported per code and rank count (median and min-max over repeats):

* wall s: the whole process (mpirun, start-up, reading, stencil, loop);
* µs/cell-step = wall s * 1e6 / (29 320 cells * steps);
* loop µs/cell-step: steps 2..S only, from the arrival times of the first
  and last per-step log lines (OpenFOAM "ExecutionTime =", oversea
  "step N t ..."), so without start-up, stencil/assembly and the first step;
* peak RSS summed over ranks, bytes/cell; p iterations/step;
* ours/theirs: oversea's median over OpenFOAM static's (whole run and loop).

Results go to bench/results/cylinder-overset-<date>.json and .md (and stdout).
"""

from __future__ import annotations

import argparse
import csv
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

REFERENCE_FILE = REPO.parent / "shared" / "reference" / "cylinder_unbounded.json"
# ../../../shared/PEER-BASELINE.md: overPimpleDyMFoam on this case, t = 42-96.
PEER = {"cd_mean": 1.3698, "cl_amplitude": 0.3550, "strouhal": 0.1677,
        "source": "shared/PEER-BASELINE.md (overPimpleDyMFoam, 9 cycles, t = 42-96)"}
METRICS = ["wall_s", "us_per_cell_step", "loop_us_per_cell_step", "peak_rss_bytes",
           "bytes_per_cell", "p_iterations_per_step"]
OVERSEA_STEP = r"^step \d+ t "
OPENFOAM_STEP = r"^ExecutionTime = "


def per_cell_step(case: ofc.CylinderCase, seconds, steps) -> float | None:
    if seconds is None or steps <= 0:
        return None
    return seconds * 1e6 / (case.n_cells * steps)


def derive(case: ofc.CylinderCase, r: harness.RunResult, extra: dict) -> dict:
    loop = extra.get("loop_wall_s")
    return {"us_per_cell_step": per_cell_step(case, r.wall_s, case.steps),
            "loop_us_per_cell_step": per_cell_step(case, loop, case.steps - 1),
            "bytes_per_cell": r.peak_rss_bytes / case.n_cells}


# --------------------------------------------------------------------------
# Contenders
# --------------------------------------------------------------------------

def openfoam_contender(case: ofc.CylinderCase, env: dict, work: Path, timeout, tag: str = ""):
    """Write and mesh the case; a harness.Contender running overPimpleDyMFoam on it."""
    root = work / f"openfoam-{case.stencil}-r{case.ranks}-s{case.steps}{tag}"
    ofc.write_case(root, case)
    print(f"OpenFOAM ({case.stencil} stencil): meshing {case.n_cells} cells for {case.ranks} "
          f"rank(s) in {root}", flush=True)
    facts = ofc.mesh(root, case, env)

    def run(i):
        log = root / f"log.overPimpleDyMFoam.{i}"
        shutil.rmtree(root / "postProcessing", ignore_errors=True)
        r = harness.run_command(ofc.solver_command(case), name="OpenFOAM", ranks=case.ranks,
                                cwd=root, env=env, log=log, timeout=timeout,
                                marks={"step_end": OPENFOAM_STEP})
        info = ofc.parse_log(log)
        if info["fatal"] or info["steps"] != case.steps:
            raise harness.HarnessError(f"overPimpleDyMFoam log {log}: {info['steps']} steps "
                                       f"(expected {case.steps}), fatal={info['fatal']}")
        p = info["fields"].get("p", {})
        extra = {"p_iterations_per_step": p.get("per_step"),
                 "p_max_iterations_per_solve": p.get("max_iterations"),
                 "U_iterations_per_step": sum(info["fields"].get(f, {}).get("per_step") or 0
                                              for f in ("Ux", "Uy")),
                 "loop_wall_s": r.between("step_end"),
                 "loop_cpu_s_rank0": info.get("loop_cpu_s"),
                 "max_courant": info["max_courant"], "case_dir": str(root), "mesh_check": facts}
        return r, extra

    name = "OpenFOAM" if case.stencil == "static" else "OpenFOAM shipped"
    return harness.Contender(name, run, derive=lambda r, x: derive(case, r, x)), root


def oversea_command(args, case: ofc.CylinderCase, out: Path) -> list[str]:
    cmd = [str(args.oversea), "run", str(args.oversea_case), "--out", str(out),
           "--set", f"time.steps={case.steps}", "--set", f"time.dt={case.dt!r}"]
    for s in args.oversea_set or []:
        cmd += ["--set", s]
    return cmd


def oversea_check(args) -> None:
    """Raise harness.Unavailable unless the binary and the case file exist."""
    if not Path(args.oversea).is_file():
        raise harness.Unavailable(f"not available: {args.oversea} not built")
    if not Path(args.oversea_case).is_file():
        raise harness.Unavailable(f"not available: {args.oversea_case} does not exist")


def check_oversea_grid(log_text: str, case: ofc.CylinderCase) -> None:
    """The background split and ratios oversea printed must be the ones the
    OpenFOAM case was built with (5 significant digits are printed)."""
    for axis, a in (("x", case.x_axis), ("y", case.y_axis)):
        want = (f"{a.n_min} cells to {axis}_min growing by {a.r_min:.5g}",
                f"{a.n_max} to {axis}_max growing by {a.r_max:.5g}")
        if not all(w in log_text for w in want):
            raise harness.Unavailable(
                f"not available: oversea's background {axis} spacing differs from the OpenFOAM "
                f"case's (expected '{want[0]}' and '{want[1]}' in its log)")
    if f"radial: {case.n_radial} layers, growth ratio {case.radial_ratio:.5g}" not in log_text:
        raise harness.Unavailable("not available: oversea's O-grid radial layers differ from the "
                                  f"OpenFOAM case's ({case.n_radial} layers, ratio "
                                  f"{case.radial_ratio:.5g})")


def oversea_contender(args, case: ofc.CylinderCase, work: Path, timeout, tag: str = ""):
    """A harness.Contender running oversea; its run raises harness.Unavailable when it cannot."""

    def run(i):
        out = work / f"oversea-r{case.ranks}-s{case.steps}{tag}-{i}"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir(parents=True)
        r = harness.run_command(oversea_command(args, case, out), name="oversea", ranks=case.ranks,
                                cwd=REPO, log=out / "stdout.log", timeout=timeout, check=False,
                                marks={"step": OVERSEA_STEP})
        summary_path = out / "summary.json"
        summary = json.loads(summary_path.read_text()) if summary_path.exists() else {}
        if r.returncode != 0:
            text = Path(r.log).read_text(errors="replace")
            reason = next((l for l in text.splitlines() if l.startswith("error")), None)
            raise harness.Unavailable("not available: oversea run failed (exit "
                                      f"{r.returncode}): "
                                      + (reason or harness.tail(r.log, 3).replace("\n", " / ")))
        flow = summary.get("flow", {})
        if summary.get("cells_total") != case.n_cells or flow.get("steps") != case.steps:
            raise harness.Unavailable(
                f"not available: oversea ran {summary.get('cells_total')} cells x "
                f"{flow.get('steps')} steps, expected {case.n_cells} x {case.steps}")
        if i == 0:
            check_oversea_grid(Path(r.log).read_text(errors="replace"), case)
        m = r.marks.get("step")
        # The first "step" line is step 1, the last step S: steps 2..S between them.
        extra = {"p_iterations_per_step": flow.get("pressure_iterations_per_step"),
                 "loop_wall_s": (m[1] - m[0]) if m and m[2] > 1 else None,
                 "time_loop_wall_s": flow.get("time_loop_wall_s"),
                 "summary": str(summary_path), "out": str(out)}
        return r, extra

    return harness.Contender("oversea", run, derive=lambda r, x: derive(case, r, x))


def progress(c: harness.Contender, row: dict) -> None:
    p = row.get("p_iterations_per_step")
    loop = row.get("loop_us_per_cell_step")
    print(f"  [{row['repeat'] + 1}] {c.name}: {row['wall_s']:.2f} s, "
          f"{row['us_per_cell_step']:.3g} µs/cell-step (loop {'—' if loop is None else f'{loop:.3g}'}), "
          f"{row['bytes_per_cell']:.0f} B/cell, p it/step {'—' if p is None else f'{p:.1f}'}, "
          f"load {row['load_before']:.2f}", flush=True)


def block_entry(c: harness.Contender) -> dict:
    return harness.contender_entry(c, METRICS)


def ratio(block: dict, ours: str, theirs: str, key: str) -> float | None:
    a, b = block["contenders"].get(ours, {}), block["contenders"].get(theirs, {})
    if "summary" not in a or "summary" not in b:
        return None
    x, y = a["summary"][key]["median"], b["summary"][key]["median"]
    return x / y if x is not None and y else None


def timing(args, env, work: Path, ranks: list[int]) -> list[dict]:
    blocks = []
    for r in ranks:
        print(f"--- timing, {r} rank(s), {args.steps} steps", flush=True)
        case = ofc.CylinderCase(steps=args.steps, dt=args.dt, ranks=r, kick=args.kick)
        foam, _ = openfoam_contender(case, env, work, args.timeout)
        ours = oversea_contender(args, case, work, args.timeout)
        ours.unavailable = args.oversea_reason
        harness.alternate([foam, ours], args.repeat, progress)
        block = {"ranks": r, "steps": args.steps, "contenders": {}}
        for c in (foam, ours):
            block["contenders"][c.name] = block_entry(c)
        if args.shipped_repeat > 0:
            shipped_case = ofc.CylinderCase(steps=args.steps, dt=args.dt, ranks=r, kick=args.kick,
                                            stencil="shipped")
            shipped, _ = openfoam_contender(shipped_case, env, work, args.timeout)
            harness.alternate([shipped], args.shipped_repeat, progress)
            block["contenders"][shipped.name] = block_entry(shipped)
        for key, name in (("wall_s", "ratio_time"), ("loop_us_per_cell_step", "ratio_loop")):
            block[name] = ratio(block, "oversea", "OpenFOAM", key)
            block[name + "_vs_shipped"] = ratio(block, "oversea", "OpenFOAM shipped", key)
        blocks.append(block)
    return blocks


# --------------------------------------------------------------------------
# Physics
# --------------------------------------------------------------------------

def oversea_history_coefficients(out: Path, case: ofc.CylinderCase) -> tuple[list, list, list]:
    """(t, Cd, Cl) from oversea's history.csv: (pressure + viscous force) / (½ρU²D·span)."""
    q = 0.5 * case.speed ** 2 * case.diameter * case.span
    t, cd, cl = [], [], []
    with open(out / "history.csv") as f:
        rows = csv.DictReader(f)
        fx = [k for k in rows.fieldnames if k.startswith("force_") and "_x_" in k]
        fy = [k for k in rows.fieldnames if k.startswith("force_") and "_y_" in k]
        for row in rows:
            t.append(float(row["time"]))
            cd.append(sum(float(row[k]) for k in fx) / q)
            cl.append(sum(float(row[k]) for k in fy) / q)
    return t, cd, cl


def references() -> dict:
    """Reference values for Re = 100 (consensus band and central values)."""
    ref = {"peer": PEER}
    try:
        data = json.loads(REFERENCE_FILE.read_text())["Re100"]
        cons = data["compilation_1"]["consensus"]
        ref["consensus"] = {"cd_mean": cons["CD_mean"], "cl_amplitude": cons["CL_amplitude"],
                            "strouhal": cons["St"], "strouhal_central": cons["St_central"],
                            "source": f"{REFERENCE_FILE} (Re100.compilation_1.consensus)"}
        ws = data.get("Wu_Shu_2009", {})
        ref["wu_shu_2009"] = {"cd_mean": ws.get("CD"), "cl_amplitude": ws.get("CL_amplitude")}
    except (OSError, KeyError, ValueError) as e:
        ref["consensus_unavailable"] = f"{REFERENCE_FILE}: {e}"
    return ref


def physics(args, env, work: Path) -> dict:
    case = ofc.CylinderCase(steps=args.physics_steps, dt=args.dt, ranks=1, kick=args.kick)
    print(f"--- physics, 1 rank, {case.steps} steps (t = {case.end_time:g} s), statistics from "
          f"t = {args.analysis_start:g} s", flush=True)
    result = {"steps": case.steps, "end_time": case.end_time, "analysis_start": args.analysis_start,
              "kick_openfoam": case.kick, "kick_oversea": "flow.initial_vortex", "codes": {},
              "references": references()}
    foam, root = openfoam_contender(case, env, work, args.timeout, tag="-physics")
    harness.alternate([foam], 1, progress)
    entry = block_entry(foam)
    if foam.runs:
        t, cd, cl = ofc.parse_force_coefficients(root)
        entry["statistics"] = ofc.shedding_statistics(t, cd, cl, args.analysis_start)
    result["codes"]["OpenFOAM"] = entry
    ours = oversea_contender(args, case, work, args.timeout, tag="-physics")
    ours.unavailable = args.oversea_reason
    harness.alternate([ours], 1, progress)
    entry = block_entry(ours)
    if ours.runs:
        run = ours.runs[0]
        flow = json.loads(Path(run["summary"]).read_text()).get("flow", {})
        entry["statistics"] = ({k: flow.get(k) for k in ("cd_mean", "cl_amplitude", "cl_rms",
                                                          "strouhal")}
                               | {"periods": flow.get("shedding_periods")}
                               if "cd_mean" in flow else None)
        t, cd, cl = oversea_history_coefficients(Path(run["out"]), case)
        entry["statistics_from_history"] = ofc.shedding_statistics(t, cd, cl, args.analysis_start)
    result["codes"]["oversea"] = entry
    return result


# --------------------------------------------------------------------------
# Report
# --------------------------------------------------------------------------

def report_markdown(result: dict) -> str:
    case = result["case"]
    m = result["machine"]
    lines = [f"# Overset cylinder, Re = 100, {case['cells']} cells — {result['date']}", "",
             f"O-grid {case['o_grid']['around']} × {case['o_grid']['radial']} (first cell "
             f"{case['o_grid']['first_cell']:g}, radial expansion {case['o_grid']['radial_expansion']:.4g}) "
             f"+ background {case['background_x']['cells']} × {case['background_y']['cells']} (core "
             f"{case['background_x']['core_cells']} × {case['background_y']['core_cells']} at "
             f"{case['background_x']['h']:.4g} × {case['background_y']['h']:.4g}), one cell in z; "
             f"dt = {case['dt']:g}, BDF2, {case['outer_iterations']} outer iteration × "
             f"{case['pressure_correctors']} pressure correctors, momentum predictor, linear-upwind; "
             f"OpenFOAM p by {case['p_solver']} (tol {case['tolerance']:g}, relTol {case['rel_tol']:g}). "
             f"Machine: {m['nproc']} cores, {m['cpu']}, {m['memory']}; load at start "
             f"{m['loadavg_at_start'][0]:.2f}. OpenFOAM {result['openfoam_version']}.", ""]
    if result.get("timing"):
        lines += [f"## Timing ({result['repeat']} repeat(s), alternating; shipped stencil "
                  f"{result['shipped_repeat']} run(s))", ""]
        header = ["ranks", "code", "steps", "wall s median (min–max)", "µs/cell-step",
                  "loop µs/cell-step (steps 2..S)", "peak RSS MiB (Σ ranks)", "bytes/cell",
                  "p iterations/step", "ours/theirs (whole run)", "ours/theirs (loop)"]
        rows = []
        for b in result["timing"]:
            for name in ("OpenFOAM", "OpenFOAM shipped", "oversea"):
                c = b["contenders"].get(name)
                if c is None:
                    continue
                label = {"OpenFOAM": "OpenFOAM (static stencil)",
                         "OpenFOAM shipped": "OpenFOAM (shipped: stencil every step)"}.get(name, name)
                if c.get("not_available"):
                    rows.append([b["ranks"], label, b["steps"], c["not_available"]] +
                                [""] * (len(header) - 4))
                    continue
                s = c["summary"]
                rss = s["peak_rss_bytes"]["median"]
                rows.append([b["ranks"], label, b["steps"], harness.fmt_stat(s["wall_s"]),
                             harness.fmt_stat(s["us_per_cell_step"]),
                             harness.fmt_stat(s["loop_us_per_cell_step"]),
                             harness.fmt(rss / 2**20 if rss else None),
                             harness.fmt(s["bytes_per_cell"]["median"]),
                             harness.fmt(s["p_iterations_per_step"]["median"]),
                             (harness.fmt(b.get("ratio_time")) +
                              f" (vs shipped {harness.fmt(b.get('ratio_time_vs_shipped'))})")
                             if name == "oversea" else "",
                             (harness.fmt(b.get("ratio_loop")) +
                              f" (vs shipped {harness.fmt(b.get('ratio_loop_vs_shipped'))})")
                             if name == "oversea" else ""])
        lines.append(harness.markdown_table(header, rows))
        lines += ["Wall = the whole process (start-up, mesh read, stencil or assembly included); "
                  "µs/cell-step = wall × 10⁶ / (cells × steps); loop = steps 2..S from the arrival "
                  "times of the per-step log lines. Memory = peak RSS per rank summed over ranks. "
                  "Ratios are medians, oversea / OpenFOAM with the static stencil (and / shipped).", ""]
    ph = result.get("physics")
    if ph:
        refs = ph["references"]
        cons = refs.get("consensus", {})
        kick = ("spin (the cylinder turning at 0.5 rad/s for t < 5 s, as the peer did)"
                if ph["kick_openfoam"] == "spin" else "vortex (oversea's initial vortex)")
        lines += [f"## Physics: one run each, {ph['steps']} steps to t = {ph['end_time']:g} s, "
                  f"statistics over whole shedding periods after t = {ph['analysis_start']:g} s", "",
                  f"Symmetry breaking: OpenFOAM {kick}, oversea {ph['kick_oversea']}.", ""]
        header = ["code", "wall s", "µs/cell-step", "mean Cd", "Cl amplitude", "Cl rms", "St",
                  "periods (window)"]
        rows = []
        for name, key in (("OpenFOAM", "statistics"), ("oversea", "statistics"),
                          ("oversea (from history.csv)", "statistics_from_history")):
            c = ph["codes"].get(name.split(" ")[0], {})
            if c.get("not_available"):
                if key == "statistics":
                    rows.append([name, c["not_available"]] + [""] * (len(header) - 2))
                continue
            run = c["runs"][0] if c.get("runs") else {}
            st = c.get(key)
            own = key == "statistics"  # the history row repeats no run figures
            if not st:
                rows.append([name, harness.fmt(run.get("wall_s")) if own else "",
                             harness.fmt(run.get("us_per_cell_step")) if own else "",
                             "fewer than two shedding periods"] + [""] * (len(header) - 4))
                continue
            window = st.get("window")
            span = f" ({window[0]:.1f}–{window[1]:.1f} s)" if window else ""
            rows.append([name, harness.fmt(run.get("wall_s")) if own else "",
                         harness.fmt(run.get("us_per_cell_step")) if own else "",
                         harness.fmt(st["cd_mean"], 4), harness.fmt(st["cl_amplitude"], 4),
                         harness.fmt(st.get("cl_rms"), 4), harness.fmt(st["strouhal"], 4),
                         f"{st.get('periods')}{span}"])
        peer = refs["peer"]
        rows.append(["peer (PEER-BASELINE.md)", "", "", peer["cd_mean"], peer["cl_amplitude"], "",
                     peer["strouhal"], "9 (42–96 s)"])
        if cons:
            rows.append(["references (consensus band)", "", "",
                         f"{cons['cd_mean'][0]}–{cons['cd_mean'][1]}",
                         f"{cons['cl_amplitude'][0]}–{cons['cl_amplitude'][1]}", "",
                         f"{cons['strouhal'][0]}–{cons['strouhal'][1]} ({cons['strouhal_central']})", ""])
        ws = refs.get("wu_shu_2009")
        if ws:
            rows.append(["Wu & Shu (2009)", "", "", ws["cd_mean"], ws["cl_amplitude"], "", "", ""])
        lines.append(harness.markdown_table(header, rows))
        lines += ["References: " + "; ".join(v["source"] for v in (peer, cons) if v) + ". "
                  "The statistics follow src/sim/CylinderMetrics.cpp for both codes (upward zero "
                  "crossings of Cl − mean; whole periods only; Cd and Cl rms time-weighted). "
                  "The peer's numbers come from its own run on the same grids.", ""]
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ofc.add_case_arguments(p)
    p.add_argument("--mode", choices=["timing", "physics", "all"], default="timing",
                   help="timing (default): short alternating runs; physics: one long run each "
                        "for Cd, Cl, St; all: both")
    p.add_argument("--steps", type=int, default=300, help="time steps of a timing run (default 300)")
    p.add_argument("--ranks", default="1,2", help="comma-separated rank counts for timing (default 1,2)")
    p.add_argument("--repeat", type=int, default=3,
                   help="timing runs per code and rank count, alternating (default 3)")
    p.add_argument("--shipped-repeat", type=int, default=1,
                   help="timing runs of OpenFOAM with the shipped (every-step) stencil per rank "
                        "count (default 1; 0 skips it)")
    p.add_argument("--physics-steps", type=int, default=4800,
                   help="time steps of the physics runs (default 4800: t = 96 s)")
    p.add_argument("--analysis-start", type=float, default=42.0,
                   help="start of the Cd/Cl/St window [s] (default 42, the peer's)")
    p.add_argument("--oversea", default=str(REPO / "build" / "oversea"), help="oversea binary")
    p.add_argument("--oversea-case", default=str(REPO / "cases" / "bench" / "cylinder-overset-peer.yaml"),
                   help="oversea case file (default cases/bench/cylinder-overset-peer.yaml)")
    p.add_argument("--oversea-set", action="append", metavar="KEY=VALUE",
                   help="extra --set override for oversea (repeatable)")
    p.add_argument("--work", default="/tmp/oversea-bench-cylinder-overset",
                   help="scratch directory for cases and logs (default /tmp/oversea-bench-cylinder-overset)")
    p.add_argument("--results", default=str(BENCH / "results"), help="where to write the report")
    p.add_argument("--timeout", type=float, help="seconds allowed per run")
    a = p.parse_args(argv)
    try:
        ranks = [int(r) for r in a.ranks.split(",") if r.strip()]
    except ValueError:
        p.error("--ranks: comma-separated integers, e.g. 1,2")
    if any(r < 1 for r in ranks) or a.repeat < 1 or a.steps < 2 or a.physics_steps < 2 \
            or a.shipped_repeat < 0:
        p.error("ranks and repeat must be >= 1, steps >= 2, shipped-repeat >= 0")

    try:
        env = ofc.openfoam_env()
    except ofc.OpenFOAMError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    work = Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    date = datetime.datetime.now().strftime("%Y-%m-%dT%H%M%S")
    try:
        oversea_check(a)
        a.oversea_reason = None
    except harness.Unavailable as e:
        a.oversea_reason = str(e)
    base = ofc.CylinderCase(steps=a.steps, dt=a.dt, kick=a.kick)
    result = {"benchmark": "cylinder-overset", "date": date, "machine": harness.machine_info(),
              "openfoam_version": ofc.version(env), "case": base.describe(), "mode": a.mode,
              "repeat": a.repeat, "shipped_repeat": a.shipped_repeat,
              "oversea_command": oversea_command(a, base, Path("OUT"))}
    print(f"cylinder-overset: {base.n_cells} cells, dt {a.dt:g}, mode {a.mode}; work dir {work}",
          flush=True)
    try:
        if a.mode in ("timing", "all"):
            result["timing"] = timing(a, env, work, ranks)
        if a.mode in ("physics", "all"):
            result["physics"] = physics(a, env, work)
    except (harness.HarnessError, ofc.OpenFOAMError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1

    harness.write_report(a.results, f"cylinder-overset-{date}", result, report_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
