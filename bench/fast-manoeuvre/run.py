#!/usr/bin/python3
"""Fast mode (coefficient hydrodynamics): how much faster than real time a manoeuvre runs.

Issue requirement: "A 60 s manoeuvre at dt = 0.05 s in fast mode runs at
least 1000x faster than real time (bench/ reports the factor)."  The goal is
absolute -- fast mode has no peer to take a ratio with -- so the factor is
reported two ways, each as median and min-max over --repeat runs (default 5):

* loop factor: summary.json ``manoeuvre.real_time_factor``, the simulated
  time over the wall time of the time loop alone, as oversea measures it;
* process factor: ``manoeuvre.simulated_time_s`` over the wall time of the
  whole process as the harness measures it -- start-up, MPI init, reading the
  case, the loop and writing history.csv, summary.json and the trajectory --
  i.e. what a user waits for.

The process time also holds the harness's own ``rss-wrap`` wrapper (a Python
start-up), so two reference launches are timed the same way, alternated with
the cases: ``/bin/true`` (the wrapper alone; the "net" column is simulated
time / (process wall - its median), what a user launching oversea directly
would see) and ``oversea --help`` (oversea's fixed start-up: loading its
libraries and initialising MPI).

Cases (all at the case files' dt = 0.05 s):

* turning-circle.yaml and zig-zag-vertical.yaml with time.steps=1200 (60 s);
* rising-s8.yaml as it stands: it stops at the surface after about 43 s, so
  its simulated time is reported and the factor uses it.

Results go to bench/results/fast-manoeuvre-<date>.json and .md (and stdout).

Example::

    /usr/bin/python3 bench/fast-manoeuvre/run.py --repeat 5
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

import harness  # noqa: E402

GOAL = 1000.0
CASES = REPO / "cases" / "submarine"
# (name, case file, overrides): 60 s at 0.05 s for the open-ended manoeuvres;
# the rise ends itself at the surface.
RUNS = [("turning circle, 60 s", "turning-circle.yaml", ["time.steps=1200"]),
        ("vertical zig-zag, 60 s", "zig-zag-vertical.yaml", ["time.steps=1200"]),
        ("rising S8, to the surface", "rising-s8.yaml", [])]
WRAPPER, STARTUP = "harness wrapper: /bin/true", "oversea start-up: oversea --help"
METRICS = ["loop_factor", "process_factor", "wall_s", "loop_wall_time_s", "simulated_time_s",
           "steps", "peak_rss_bytes"]


def oversea_contender(args, name: str, case: str, overrides: list[str], work: Path) -> harness.Contender:
    def run(i):
        if not Path(args.oversea).is_file():
            raise harness.Unavailable(f"not available: {args.oversea} not built")
        out = work / f"{Path(case).stem}-{i}"
        shutil.rmtree(out, ignore_errors=True)
        out.mkdir(parents=True)
        cmd = [str(args.oversea), "run", str(CASES / case), "--out", str(out)]
        for s in overrides:
            cmd += ["--set", s]
        r = harness.run_command(cmd, name=name, cwd=REPO, log=out / "stdout.log",
                                timeout=args.timeout, check=False)
        summary_path = out / "summary.json"
        m = json.loads(summary_path.read_text()).get("manoeuvre") if summary_path.exists() else None
        if r.returncode != 0 or not m:
            raise harness.Unavailable(f"not available: oversea run failed (exit {r.returncode}"
                                      f"{'' if m else ', no manoeuvre figures'}): "
                                      + harness.tail(r.log, 3).replace("\n", " / "))
        return r, {"simulated_time_s": m["simulated_time_s"], "loop_wall_time_s": m["loop_wall_time_s"],
                   "loop_factor": m["real_time_factor"], "steps": m["steps"], "dt": m["dt"],
                   "out": str(out)}

    return harness.Contender(name, run, derive=lambda r, x: {"process_factor": x["simulated_time_s"] / r.wall_s})


def launch_contender(args, name: str, cmd: list[str]) -> harness.Contender:
    # The same launch path as the cases (harness -> rss-wrap -> child), to size fixed costs.
    def run(i):
        if not Path(cmd[0]).is_file():
            raise harness.Unavailable(f"not available: {cmd[0]} not found")
        return harness.run_command(cmd, name=name, cwd=REPO, timeout=args.timeout), {}
    return harness.Contender(name, run)


def verdict(s: dict) -> str:
    med = s.get("median")
    return "—" if med is None else ("met" if med >= GOAL else "MISS")


def report_markdown(result: dict) -> str:
    rows = []
    for name, entry in result["cases"].items():
        if "not_available" in entry:
            rows.append([name, entry["not_available"]] + [""] * 8)
            continue
        s = entry["summary"]
        rows.append([name, harness.fmt(s["simulated_time_s"]["median"]), harness.fmt(s["steps"]["median"]),
                     harness.fmt_stat(s["loop_factor"]), harness.fmt(s["loop_factor"]["spread"], 2),
                     verdict(s["loop_factor"]),
                     harness.fmt_stat(s["process_factor"]), harness.fmt(s["process_factor"]["spread"], 2),
                     verdict(s["process_factor"]), harness.fmt_stat(s["process_factor_net"])])
    launches = [[name, entry.get("not_available") or harness.fmt_stat(entry["summary"]["wall_s"])]
                for name, entry in result["launches"].items()]
    load = result["machine"]["loadavg_at_start"]
    return (f"# Fast-mode manoeuvres: real-time factor ({result['date']}, {result['repeat']} repeats, "
            f"load {load[0]:.2f} at start)\n\n"
            + harness.markdown_table(
                ["case", "simulated s", "steps", "loop factor median (min–max)", "spread", f"loop ≥ {GOAL:g}",
                 "process factor median (min–max)", "spread", f"process ≥ {GOAL:g}",
                 "process factor net of wrapper"], rows)
            + "\nloop factor = summary.json manoeuvre.real_time_factor (time loop only); process factor = "
              "simulated time / whole-process wall time (start-up, MPI init, case reading, outputs, and "
              "the harness's rss-wrap wrapper); net = the same with the wrapper's median wall time "
              "subtracted.\n\nReference launches, timed the same way:\n\n"
            + harness.markdown_table(["launch", "wall s median (min–max)"], launches))


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                epilog="Runs turning-circle, zig-zag-vertical (both 1200 steps) and rising-s8, "
                                       "alternating, and reports loop and whole-process real-time factors.")
    p.add_argument("--oversea", default=str(REPO / "build" / "oversea"), help="the oversea binary")
    p.add_argument("--repeat", type=int, default=5, help="runs per case (default 5)")
    p.add_argument("--timeout", type=float, default=120, help="seconds per run before it is killed")
    p.add_argument("--work", default="/tmp/oversea-bench-fast-manoeuvre", help="run directories and logs")
    p.add_argument("--results", default=str(BENCH / "results"), help="where the report goes")
    a = p.parse_args(argv)

    work = Path(a.work)
    cases = [oversea_contender(a, name, case, sets, work) for name, case, sets in RUNS]
    launches = [launch_contender(a, WRAPPER, ["/bin/true"]),
                launch_contender(a, STARTUP, [str(a.oversea), "--help"])]
    print(f"{len(cases)} fast-mode cases + {len(launches)} reference launches, {a.repeat} repeat(s), "
          f"runs in {work}")
    harness.alternate(cases + launches, a.repeat, progress=lambda c, row: print(
        f"  [{row['repeat'] + 1}] {c.name}: {row['wall_s']:.3f} s"
        + (f", loop factor {row['loop_factor']:.0f}, process factor {row['process_factor']:.0f}"
           if "loop_factor" in row else ""), flush=True))

    wrapper_s = harness.stats([r["wall_s"] for r in launches[0].runs])["median"] or 0.0
    for c in cases:  # net of the wrapper: needs its median, so only after all runs
        for row in c.runs:
            row["process_factor_net"] = row["simulated_time_s"] / max(row["wall_s"] - wrapper_s, 1e-9)
    date = datetime.datetime.now().strftime("%Y-%m-%dT%H%M%S")
    result = {"benchmark": "fast-mode manoeuvre real-time factor", "date": date, "goal": GOAL,
              "repeat": a.repeat, "oversea": a.oversea, "machine": harness.machine_info(),
              "cases": {c.name: harness.contender_entry(c, METRICS + ["process_factor_net"]) for c in cases},
              "launches": {c.name: harness.contender_entry(c, ["wall_s"]) for c in launches}}
    for entry in result["cases"].values():
        if "summary" in entry:
            entry["meets_goal"] = {k: entry["summary"][k]["median"] >= GOAL
                                   for k in ("loop_factor", "process_factor", "process_factor_net")}
    harness.write_report(a.results, f"fast-manoeuvre-{date}", result, report_markdown(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
