#!/usr/bin/python3
"""Side-by-side performance harness (Python 3 standard library only).

Runs commands -- serially or under ``mpirun -np N --oversubscribe`` -- and
measures, per run:

* wall time: ``time.perf_counter()`` around the whole launch (``mpirun``
  included), i.e. what a user waits for; optionally also the arrival times
  of output lines matching given patterns ("marks", e.g. a solver's per-step
  line), to time a loop without the start-up;
* peak resident memory summed over all ranks.  Every rank is started through
  this module's own wrapper mode (``harness.py rss-wrap DIR -- CMD ...``),
  which runs the real program as its child, waits for it, and writes the
  child's ``getrusage(RUSAGE_CHILDREN).ru_maxrss`` (the kernel's high-water
  mark of the resident set, the same number as ``VmHWM`` in
  ``/proc/<pid>/status``) to ``DIR/rss.<rank>``.  The rank is read from
  ``OMPI_COMM_WORLD_RANK`` (or ``PMIX_RANK``/``PMI_RANK``; 0 for a serial run).
  The harness then sums the per-rank peaks.  Why not the alternatives:
  ``getrusage(RUSAGE_CHILDREN)`` in the harness itself gives the *maximum*
  over all descendants, not the sum, and polling ``/proc`` misses the peak
  reached just before exit.  Caveats, stated in every report: the sum of
  per-rank peaks is an upper bound if the ranks peak at different moments,
  and each rank's RSS includes its own copy of shared-library pages (a fixed
  cost per rank, not per cell); the memory of ``mpirun``/``orted`` and of the
  wrapper itself is not counted.

Contenders are repeated R times in alternation (A B A B ...), so that slow
drifts of a noisy, shared machine hit all of them alike; each metric is
reported as median, min, max and spread = (max - min) / median.  Results can
be written as JSON and as a Markdown table.

Used as a library (see ``bench/cavity3d/run.py``) or from the command line to
compare arbitrary commands::

    /usr/bin/python3 bench/harness.py compare --repeat 3 --ranks 2 \\
        --cmd 'A=sleep 0.2' --cmd 'B=sleep 0.3' --json out.json --md out.md
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import platform
import re
import resource
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Optional, Sequence

HARNESS = Path(__file__).resolve()
PYTHON = "/usr/bin/python3" if Path("/usr/bin/python3").exists() else sys.executable

MPI_ROOT_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1"}


class HarnessError(RuntimeError):
    """A benchmark could not be run (missing tool, failed command, ...)."""


# --------------------------------------------------------------------------
# Running one command
# --------------------------------------------------------------------------

@dataclass
class RunResult:
    """One measured run of one command."""

    name: str
    ranks: int
    wall_s: float
    peak_rss_bytes: int  # summed over ranks
    rss_per_rank_bytes: list[int]
    returncode: int
    log: str  # path of the combined stdout+stderr log
    load_before: float  # 1-minute load average when the run started
    # For each mark name: [seconds from launch of its first matching output
    # line, of its last, number of matches] (see run_command).
    marks: dict = field(default_factory=dict)

    def as_dict(self) -> dict:
        return dict(self.__dict__)

    def between(self, mark: str) -> Optional[float]:
        """Seconds between the first and the last line matching ``mark``."""
        m = self.marks.get(mark)
        return m[1] - m[0] if m and m[2] > 1 else None


def mpi_launcher(ranks: int) -> list[str]:
    """The ``mpirun`` prefix for ``ranks`` ranks ([] for a serial run)."""
    if ranks <= 1:
        return []
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        raise HarnessError("mpirun not found: install Open MPI (apt-get install openmpi-bin)")
    return [mpirun, "-np", str(ranks), "--oversubscribe"]


def run_command(
    cmd: Sequence[str],
    *,
    name: str = "",
    ranks: int = 1,
    cwd: Optional[str | os.PathLike] = None,
    env: Optional[dict] = None,
    log: Optional[str | os.PathLike] = None,
    timeout: Optional[float] = None,
    check: bool = True,
    marks: Optional[dict[str, str]] = None,
) -> RunResult:
    """Run ``cmd`` once (under mpirun if ``ranks`` > 1) and measure it.

    stdout and stderr go to ``log`` (if not given: a temporary file, deleted
    again after a successful run, and RunResult.log is then ''), read
    line by line as they arrive: ``marks`` maps names to regular expressions,
    and the arrival times of the first and last matching lines are recorded
    (e.g. the per-step lines of a solver, to time its loop without start-up;
    the resolution is that of the program's flushing).  With ``check`` a
    non-zero exit raises HarnessError quoting the log's tail.
    """
    env = dict(os.environ if env is None else env)
    if ranks > 1 and hasattr(os, "geteuid") and os.geteuid() == 0:
        env.update(MPI_ROOT_ENV)
    if cwd is not None:
        env["PWD"] = str(Path(cwd).resolve())  # some programs (OpenFOAM) warn if PWD != cwd
    temporary_log = log is None
    if temporary_log:
        fd, log = tempfile.mkstemp(prefix="bench-", suffix=".log")
        os.close(fd)
    log = str(log)
    patterns = {k: re.compile(v.encode()) for k, v in (marks or {}).items()}
    seen: dict[str, list] = {}
    timed_out = threading.Event()
    with tempfile.TemporaryDirectory(prefix="bench-rss-") as rssdir:
        full = mpi_launcher(ranks) + [PYTHON, str(HARNESS), "rss-wrap", rssdir, "--", *cmd]
        load = os.getloadavg()[0]
        with open(log, "wb") as out:
            t0 = time.perf_counter()
            try:
                proc = subprocess.Popen(full, cwd=cwd, env=env, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, start_new_session=True)
            except FileNotFoundError as e:
                raise HarnessError(f"cannot start {full[0]}: {e}") from e

            def kill():
                timed_out.set()
                try:
                    os.killpg(proc.pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
            timer = threading.Timer(timeout, kill) if timeout else None
            if timer:
                timer.start()
            try:
                for line in proc.stdout:
                    t = time.perf_counter() - t0
                    out.write(line)
                    for k, pat in patterns.items():
                        if pat.search(line):
                            m = seen.setdefault(k, [t, t, 0])
                            m[1], m[2] = t, m[2] + 1
                proc.wait()
            finally:
                if timer:
                    timer.cancel()
            wall = time.perf_counter() - t0
        if timed_out.is_set():
            raise HarnessError(f"{name or cmd[0]}: timed out after {timeout} s (log {log})")
        rss = []
        for r in range(ranks):
            p = Path(rssdir) / f"rss.{r}"
            rss.append(int(p.read_text()) if p.exists() else -1)
    if check and proc.returncode != 0:
        raise HarnessError(
            f"{name or cmd[0]} failed with exit status {proc.returncode}; "
            f"last lines of {log}:\n{tail(log)}")
    if check and any(v < 0 for v in rss):
        raise HarnessError(f"{name or cmd[0]}: no memory record from some rank (log {log})")
    if temporary_log and proc.returncode == 0:
        os.unlink(log)
        log = ""
    return RunResult(name=name, ranks=ranks, wall_s=wall, peak_rss_bytes=sum(max(v, 0) for v in rss),
                     rss_per_rank_bytes=rss, returncode=proc.returncode, log=log, load_before=load,
                     marks=seen)


def tail(path: str | os.PathLike, lines: int = 15) -> str:
    """The last ``lines`` lines of a text file ('' if unreadable)."""
    try:
        text = Path(path).read_text(errors="replace")
    except OSError:
        return ""
    return "\n".join(text.splitlines()[-lines:])


def _rss_wrap(outdir: str, cmd: list[str]) -> int:
    """Wrapper mode: run ``cmd``, record its peak RSS, return its exit status."""
    rank = next((os.environ[k] for k in ("OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK")
                 if k in os.environ), "0")
    try:
        child = subprocess.Popen(cmd)
    except OSError as e:
        print(f"harness rss-wrap: cannot start {cmd[0]}: {e}", file=sys.stderr)
        return 127
    for sig in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(sig, lambda s, _f: child.send_signal(s))
    rc = child.wait()
    kib = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss  # KiB on Linux
    Path(outdir, f"rss.{rank}").write_text(str(kib * 1024))
    return rc if rc >= 0 else 128 - rc


# --------------------------------------------------------------------------
# Alternating repeats and statistics
# --------------------------------------------------------------------------

class Unavailable(Exception):
    """Raised by a contender's run when it cannot be measured (the message says why).

    ``alternate`` records the reason and runs that contender no more: a
    missing feature is reported as such, never as a number.
    """


@dataclass
class Contender:
    """A named thing to measure: ``run(i)`` performs measured run number i.

    ``run`` returns a RunResult plus a dict of extra per-run metrics (e.g.
    solver iteration counts parsed from a log), or raises Unavailable;
    ``derive`` turns one run into further numbers (e.g. µs per cell per
    iteration).  ``unavailable`` holds the reason once it is known (it may
    also be set beforehand to skip the contender).
    """

    name: str
    run: Callable[[int], tuple[RunResult, dict]]
    derive: Callable[[RunResult, dict], dict] = lambda r, extra: {}
    unavailable: Optional[str] = None
    runs: list[dict] = field(default_factory=list)


def print_run(c: Contender, row: dict) -> None:
    """Default progress line of ``alternate``."""
    print(f"  [{row['repeat'] + 1}] {c.name}: {row['wall_s']:.2f} s, "
          f"{row['peak_rss_bytes'] / 2**20:.1f} MiB (load {row['load_before']:.2f})", flush=True)


def alternate(contenders: Sequence[Contender], repeat: int,
              progress: Callable[[Contender, dict], None] = print_run) -> None:
    """Run each available contender ``repeat`` times, in the order A B A B ...

    ``progress(contender, row)`` is called after each run; a contender whose
    run raises Unavailable is reported once on stdout and skipped thereafter.
    """
    for i in range(repeat):
        for c in contenders:
            if c.unavailable:
                continue
            try:
                res, extra = c.run(i)
            except Unavailable as e:
                c.unavailable = str(e)
                print(f"  {c.name}: {c.unavailable}", flush=True)
                continue
            row = {"repeat": i, **res.as_dict(), **extra}
            row.update(c.derive(res, extra))
            c.runs.append(row)
            progress(c, row)


def stats(values: Sequence[float]) -> dict:
    """Median, min, max, spread = (max - min) / median and n of ``values``."""
    vals = [float(v) for v in values if v is not None]
    if not vals:
        return {"n": 0, "median": None, "min": None, "max": None, "spread": None}
    med = statistics.median(vals)
    return {"n": len(vals), "median": med, "min": min(vals), "max": max(vals),
            "spread": (max(vals) - min(vals)) / med if med else None}


def summarize(runs: Sequence[dict], keys: Sequence[str]) -> dict:
    """``stats`` of each numeric key over a contender's runs."""
    return {k: stats([r[k] for r in runs if isinstance(r.get(k), (int, float))]) for k in keys}


def load_module(path: str | os.PathLike, name: str):
    """Loads the Python file `path` as module `name` (bench scripts share
    helpers across folders that are not packages, and several files share a
    file name, so each is loaded under its own name)."""
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


def contender_entry(c: Contender, keys: Sequence[str]) -> dict:
    """A contender's runs and their summary over `keys`, or why it did not run."""
    if c.unavailable:
        return {"not_available": c.unavailable, "runs": c.runs}
    return {"runs": c.runs, "summary": summarize(c.runs, keys)}


def machine_info() -> dict:
    """What the numbers were measured on."""
    model = ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        mem = Path("/proc/meminfo").read_text().splitlines()[0].split(":", 1)[1].strip()
    except (OSError, IndexError):
        pass
    return {"host": platform.node(), "nproc": os.cpu_count(), "cpu": model, "memory": mem,
            "kernel": platform.release(), "python": platform.python_version(),
            "loadavg_at_start": os.getloadavg()}


# --------------------------------------------------------------------------
# Output
# --------------------------------------------------------------------------

def fmt(x, digits: int = 3) -> str:
    """A number for a table: 3 significant digits, '—' for None."""
    if x is None:
        return "—"
    if isinstance(x, str):
        return x
    if isinstance(x, int) and abs(x) >= 1000:
        return f"{x:,}".replace(",", " ")
    return f"{x:.{digits}g}" if abs(x) < 10 ** digits else f"{x:.0f}"


def fmt_stat(s: Optional[dict], digits: int = 3) -> str:
    """'median (min–max)' of a ``stats`` dict."""
    if not s or s.get("median") is None:
        return "—"
    if s["n"] == 1:
        return fmt(s["median"], digits)
    return f"{fmt(s['median'], digits)} ({fmt(s['min'], digits)}–{fmt(s['max'], digits)})"


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub-flavoured Markdown table."""
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out) + "\n"


def write_json(path: str | os.PathLike, data: dict) -> None:
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")


def write_report(results_dir: str | os.PathLike, stem: str, data: dict, markdown: str) -> None:
    """Writes ``<stem>.json`` and ``<stem>.md`` into results_dir, prints the
    Markdown and says where both went: the common end of every benchmark."""
    out = Path(results_dir)
    write_json(out / f"{stem}.json", data)
    (out / f"{stem}.md").write_text(markdown)
    print()
    print(markdown)
    print(f"wrote {out / (stem + '.json')} and .md")


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def _compare_main(args: argparse.Namespace) -> int:
    contenders = []
    for spec in args.cmd:
        name, sep, command = spec.partition("=")
        if not sep:
            name, command = spec.split()[0], spec
        argv = shlex.split(command)

        def run(i, argv=argv, name=name):
            return run_command(argv, name=name, ranks=args.ranks), {}
        contenders.append(Contender(name, run))
    print(f"{len(contenders)} contender(s), {args.repeat} repeat(s), {args.ranks} rank(s)")
    alternate(contenders, args.repeat)
    keys = ["wall_s", "peak_rss_bytes"]
    result = {"machine": machine_info(), "ranks": args.ranks, "repeat": args.repeat,
              "contenders": {c.name: {"runs": c.runs, "summary": summarize(c.runs, keys)}
                             for c in contenders}}
    base = contenders[0].name
    base_wall = result["contenders"][base]["summary"]["wall_s"]["median"]
    rows = []
    for c in contenders:
        s = result["contenders"][c.name]["summary"]
        ratio = s["wall_s"]["median"] / base_wall if base_wall else None
        rows.append([c.name, fmt_stat(s["wall_s"]), fmt(s["wall_s"]["spread"]),
                     fmt(s["peak_rss_bytes"]["median"] / 2**20), fmt(ratio)])
    table = markdown_table(["contender", "wall s median (min–max)", "spread",
                            "peak RSS MiB (sum over ranks)", f"time / {base}"], rows)
    print(table)
    if args.json:
        write_json(args.json, result)
    if args.md:
        Path(args.md).write_text(table)
    return 0


def main(argv: Optional[Sequence[str]] = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    # Wrapper mode is parsed by hand: everything after '--' belongs to the child.
    if argv[:1] == ["rss-wrap"]:
        if len(argv) < 4 or argv[2] != "--":
            print("usage: harness.py rss-wrap OUTDIR -- CMD [ARGS...]", file=sys.stderr)
            return 2
        return _rss_wrap(argv[1], argv[3:])
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="mode", required=True)
    sub.add_parser("rss-wrap", help="internal: run CMD and record its peak RSS (OUTDIR -- CMD ...)")
    c = sub.add_parser("compare", help="time commands side by side, alternating A B A B ...")
    c.add_argument("--cmd", action="append", required=True, metavar="NAME=COMMAND",
                   help="a contender (repeatable); the first is the baseline of the ratio column")
    c.add_argument("--ranks", type=int, default=1, help="MPI ranks (1: no mpirun)")
    c.add_argument("--repeat", type=int, default=3, help="runs per contender")
    c.add_argument("--json", help="write the results here")
    c.add_argument("--md", help="write the Markdown table here")
    args = p.parse_args(argv)
    try:
        return _compare_main(args)
    except HarnessError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
