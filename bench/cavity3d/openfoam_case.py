#!/usr/bin/python3
"""Generate (and optionally mesh and run) the OpenFOAM v1912 3-D lid-driven cavity.

The case, matching what ``bench/cavity3d/run.py`` asks of oversea:

* domain: the unit cube [0, 1]^3, N x N x N uniform hexahedra (blockMesh);
* lid: the plane y = 1 (patch ``movingWall``; in oversea's cartesian-box the
  patch ``y_max``) slides at U = (1, 0, 0) m/s, i.e. in +x; the other five
  faces are no-slip walls (``fixedWalls``).  y is "up" as in the classic 2-D
  cavity, z is the spanwise direction;
* laminar, nu = U L / Re (Re = 100 -> nu = 0.01 m^2/s), p kinematic with
  zeroGradient on all walls and pRefCell 0 / pRefValue 0;
* pimpleFoam, backward (BDF2) in time, fixed dt = Co h / U (Co = 0.5 at the
  lid by default), a fixed number of steps, PIMPLE with nOuterCorrectors = K
  (no residualControl, so always exactly K), nCorrectors = 2,
  momentumPredictor yes, no under-relaxation (all factors 1);
* schemes: Gauss linear gradients, Gauss linearUpwind grad(U) for
  div(phi,U), Gauss linear corrected laplacian, linear interpolation,
  corrected snGrad;
* solvers: p by GAMG (GaussSeidel smoother; or --p-solver pcg: PCG+DIC, or
  pbicgstab: PBiCGStab+DIC -- DILU is refused, p being symmetric) to
  tolerance 1e-6 with relTol 0.01, pFinal relTol 0 (v1912 uses pFinal for the
  last corrector of every outer iteration); U by PBiCGStab+DILU to 1e-6 with
  relTol 0.01, UFinal (last outer iteration) relTol 0;
* no field output during the run (writeInterval past the end), binary mesh;
* decomposition for R > 1 ranks with decomposePar, method simple, n = (1 1 R)
  (slabs across the spanwise z direction), or hierarchical with R split into
  three near-equal factors (pencils/blocks).  scotch and metis are not
  offered: Debian's libopenfoam ships only their dummy stub libraries.

Debian's package has no RunFunctions/wmake: the utilities are run by hand
(blockMesh, decomposePar, then ``pimpleFoam`` or ``mpirun -np R pimpleFoam
-parallel``).  ``parse_log`` extracts steps, outer iterations and linear-solver
iteration counts from a pimpleFoam log.

Example::

    /usr/bin/python3 bench/cavity3d/openfoam_case.py /tmp/cav16 --cells 16 --ranks 2 --mesh --run
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
| {generated:<77}|
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

P_SOLVERS = {
    "gamg": "solver GAMG; smoother GaussSeidel;",
    "pcg": "solver PCG; preconditioner DIC;",
    "pbicgstab": "solver PBiCGStab; preconditioner DIC;",  # p is symmetric here: DIC, not DILU
}


class OpenFOAMError(RuntimeError):
    """OpenFOAM is missing or one of its utilities failed."""


@dataclass
class CavityCase:
    """Parameters of the cavity case; ``dt`` defaults to Co h / U."""

    cells: int = 64
    steps: int = 10
    outer: int = 3
    correctors: int = 2
    re: float = 100.0
    lid_speed: float = 1.0
    courant: float = 0.5
    ranks: int = 1
    decomposition: str = "simple"
    p_solver: str = "gamg"
    tolerance: float = 1e-6
    rel_tol: float = 0.01
    dt: Optional[float] = None

    @property
    def h(self) -> float:
        return 1.0 / self.cells

    @property
    def nu(self) -> float:
        return self.lid_speed * 1.0 / self.re

    @property
    def time_step(self) -> float:
        return self.dt if self.dt is not None else self.courant * self.h / self.lid_speed

    @property
    def n_cells(self) -> int:
        return self.cells ** 3

    def describe(self) -> dict:
        """The case parameters, for reports."""
        return {"cells_per_edge": self.cells, "cells": self.n_cells, "steps": self.steps,
                "outer_iterations": self.outer, "pressure_correctors": self.correctors,
                "re": self.re, "nu": self.nu, "lid": "y = 1 plane moving at +x",
                "lid_speed": self.lid_speed, "dt": self.time_step,
                "courant_lid": self.lid_speed * self.time_step / self.h,
                "end_time": self.steps * self.time_step, "ranks": self.ranks,
                "decomposition": self.decomposition if self.ranks > 1 else None,
                "p_solver": self.p_solver, "tolerance": self.tolerance, "rel_tol": self.rel_tol,
                "time_scheme": "backward", "convection": "Gauss linearUpwind grad(U)",
                "laplacian": "Gauss linear corrected"}


# --------------------------------------------------------------------------
# Environment
# --------------------------------------------------------------------------

def openfoam_bashrc() -> Path:
    """The environment script of the Debian openfoam package."""
    try:
        out = subprocess.run(["dpkg-query", "-L", "openfoam"], capture_output=True, text=True)
        hits = [l for l in out.stdout.splitlines() if l.endswith("etc/bashrc")]
        if out.returncode == 0 and hits:
            return Path(hits[0])
    except FileNotFoundError:
        pass
    fallback = Path("/usr/share/openfoam/etc/bashrc")
    if fallback.exists() and shutil.which("pimpleFoam"):
        return fallback
    raise OpenFOAMError("openfoam not installed: run apt-get install -y openfoam")


def openfoam_env() -> dict:
    """os.environ plus what OpenFOAM's bashrc sets (its 'No such file' noise dropped)."""
    rc = openfoam_bashrc()
    out = subprocess.run(["bash", "-c", f". {rc} >/dev/null 2>&1; env -0"],
                         capture_output=True)
    env = dict(os.environ)
    for item in out.stdout.split(b"\0"):
        k, sep, v = item.decode(errors="replace").partition("=")
        if sep and k:
            env[k] = v
    for tool in ("blockMesh", "pimpleFoam", "decomposePar"):
        if shutil.which(tool, path=env.get("PATH")) is None:
            raise OpenFOAMError(f"{tool} not found after sourcing {rc}: "
                                "run apt-get install -y openfoam")
    return env


def version(env: dict) -> str:
    return env.get("WM_PROJECT_VERSION", "unknown")


# --------------------------------------------------------------------------
# Case files
# --------------------------------------------------------------------------

def write_foam_file(root: Path, rel: str, cls: str, body: str, generator: str) -> None:
    """Writes case file `rel` under `root` with the FoamFile header, naming
    the bench script that wrote it (every bench's OpenFOAM case uses this)."""
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    loc, obj = rel.rsplit("/", 1)
    generated = f"Generated by oversea {generator}, OpenFOAM v1912"
    path.write_text(HEADER.format(generated=generated, cls=cls, loc=loc, obj=obj) + body.strip() + "\n")


def _file(root: Path, rel: str, cls: str, body: str) -> None:
    write_foam_file(root, rel, cls, body, "bench/cavity3d/openfoam_case.py")


def decomposition_split(c: CavityCase) -> tuple[int, int, int]:
    """Subdomains along x, y, z: (1, 1, R) for simple, near-equal factors for hierarchical."""
    r = max(c.ranks, 1)
    if c.decomposition != "hierarchical":
        return (1, 1, r)
    f = [1, 1, 1]
    k, rest = 2, r
    primes = []
    while rest > 1:
        while rest % k == 0:
            primes.append(k)
            rest //= k
        k += 1
    for q in sorted(primes, reverse=True):
        f[f.index(min(f))] *= q
    return tuple(sorted(f))  # the most cuts across z, then y


def write_case(root: str | os.PathLike, c: CavityCase) -> Path:
    """Write the case dictionaries under ``root`` (created; old mesh removed)."""
    if c.p_solver not in P_SOLVERS:
        raise ValueError(f"p solver must be one of {sorted(P_SOLVERS)}")
    split = decomposition_split(c)
    if c.ranks > 1 and any(c.cells % k for k in split):
        raise ValueError(f"{c.decomposition} decomposition {split} needs cells ({c.cells}) "
                         f"divisible by each factor")
    root = Path(root)
    for d in ["constant/polyMesh"] + [str(p.name) for p in root.glob("processor*")]:
        shutil.rmtree(root / d, ignore_errors=True)
    n = c.cells
    _file(root, "system/blockMeshDict", "dictionary", f"""
convertToMeters 1;

vertices
(
    (0 0 0) (1 0 0) (1 1 0) (0 1 0)
    (0 0 1) (1 0 1) (1 1 1) (0 1 1)
);

blocks
(
    hex (0 1 2 3 4 5 6 7) ({n} {n} {n}) simpleGrading (1 1 1)
);

boundary
(
    movingWall   // the lid, y = 1
    {{
        type wall;
        faces ((3 7 6 2));
    }}
    fixedWalls
    {{
        type wall;
        faces
        (
            (0 4 7 3)  // x = 0
            (2 6 5 1)  // x = 1
            (1 5 4 0)  // y = 0
            (0 3 2 1)  // z = 0
            (4 5 6 7)  // z = 1
        );
    }}
);
""")
    end = c.steps * c.time_step
    _file(root, "system/controlDict", "dictionary", f"""
application     pimpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {end!r};
deltaT          {c.time_step!r};
writeControl    timeStep;
writeInterval   {c.steps + 1000};   // never: no field output inside the measured run
purgeWrite      0;
writeFormat     binary;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   12;
runTimeModifiable false;
adjustTimeStep  no;
""")
    _file(root, "system/fvSchemes", "dictionary", """
ddtSchemes      { default backward; }
gradSchemes     { default Gauss linear; }
divSchemes
{
    default         none;
    div(phi,U)      Gauss linearUpwind grad(U);
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
    _file(root, "system/fvSolution", "dictionary", f"""
solvers
{{
    p
    {{
        {P_SOLVERS[c.p_solver]}
        tolerance       {c.tolerance!r};
        relTol          {c.rel_tol!r};
    }}
    pFinal
    {{
        $p;
        relTol          0;
    }}
    U
    {{
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       {c.tolerance!r};
        relTol          {c.rel_tol!r};
    }}
    UFinal
    {{
        $U;
        relTol          0;
    }}
}}

PIMPLE
{{
    momentumPredictor   yes;
    nOuterCorrectors    {c.outer};
    nCorrectors         {c.correctors};
    nNonOrthogonalCorrectors 0;
    pRefCell            0;
    pRefValue           0;
    // no residualControl: always exactly nOuterCorrectors outer iterations
}}

relaxationFactors
{{
    equations {{ ".*" 1; }}
    fields    {{ ".*" 1; }}
}}
""")
    _file(root, "system/decomposeParDict", "dictionary", f"""
numberOfSubdomains {max(c.ranks, 1)};
method          {c.decomposition};
coeffs
{{
    n           ({split[0]} {split[1]} {split[2]});
    delta       0.001;
    order       xyz;
}}
""")
    _file(root, "constant/transportProperties", "dictionary", f"""
transportModel  Newtonian;
nu              {c.nu!r};   // U L / Re with U = {c.lid_speed}, L = 1, Re = {c.re}
""")
    _file(root, "constant/turbulenceProperties", "dictionary", "simulationType laminar;")
    _file(root, "0/U", "volVectorField", f"""
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{{
    movingWall {{ type fixedValue; value uniform ({c.lid_speed!r} 0 0); }}
    fixedWalls {{ type noSlip; }}
}}
""")
    _file(root, "0/p", "volScalarField", """
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    movingWall { type zeroGradient; }
    fixedWalls { type zeroGradient; }
}
""")
    return root


# --------------------------------------------------------------------------
# Running the utilities
# --------------------------------------------------------------------------

def utility(root: Path, env: dict, *argv: str) -> None:
    """Run an OpenFOAM utility in the case, log to log.<name>, raise on failure."""
    log = root / f"log.{argv[0]}"
    env = dict(env, PWD=str(root.resolve()))
    with open(log, "w") as out:
        rc = subprocess.run(list(argv), cwd=root, env=env, stdout=out, stderr=subprocess.STDOUT).returncode
    text = log.read_text(errors="replace")
    if rc != 0 or "FOAM FATAL" in text:
        tail = "\n".join(text.splitlines()[-20:])
        raise OpenFOAMError(f"{argv[0]} failed in {root} (exit {rc}); end of {log}:\n{tail}")


def mesh(root: str | os.PathLike, c: CavityCase, env: dict) -> None:
    """blockMesh, then decomposePar when running on more than one rank."""
    root = Path(root)
    utility(root, env, "blockMesh")
    if c.ranks > 1:
        utility(root, env, "decomposePar", "-force")


def solver_command(c: CavityCase) -> list[str]:
    """pimpleFoam's command line, without the mpirun prefix."""
    return ["pimpleFoam", "-parallel"] if c.ranks > 1 else ["pimpleFoam"]


# --------------------------------------------------------------------------
# Log parsing
# --------------------------------------------------------------------------

SOLVE_RE = re.compile(r"^(\w+):\s+Solving for (\w+), Initial residual = (\S+), "
                      r"Final residual = (\S+), No Iterations (\d+)")
TIME_RE = re.compile(r"^Time = (\S+)")
OUTER_RE = re.compile(r"^PIMPLE: [Ii]teration (\d+)")
CLOCK_RE = re.compile(r"^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s")
COURANT_RE = re.compile(r"^Courant Number mean: (\S+) max: (\S+)")


def parse_log(path: str | os.PathLike) -> dict:
    """Steps, outer iterations and linear-solver iterations from a pimpleFoam log.

    Returns counts per field (p, Ux, ...): total iterations, solves, and
    iterations per time step; ``outer_per_step`` as seen in the log; the
    ExecutionTime (CPU s of rank 0) and ClockTime (wall s, whole seconds) of
    the first and last steps; ``loop_wall_s`` = ClockTime(last) - ClockTime(first)
    covers steps 2..N and so excludes start-up; max Courant number.
    """
    steps, outer, clocks, courant = 0, [], [], 0.0
    fields: dict[str, dict] = {}
    fatal = False
    for line in Path(path).read_text(errors="replace").splitlines():
        line = line.strip()
        if TIME_RE.match(line):
            steps += 1
            outer.append(0)
        elif (m := OUTER_RE.match(line)) and outer:
            outer[-1] = max(outer[-1], int(m.group(1)))
        elif m := SOLVE_RE.match(line):
            f = fields.setdefault(m.group(2), {"solver": m.group(1), "solves": 0, "iterations": 0,
                                               "max_iterations": 0, "last_final_residual": None})
            it = int(m.group(5))
            f["solves"] += 1
            f["iterations"] += it
            f["max_iterations"] = max(f["max_iterations"], it)
            f["last_final_residual"] = float(m.group(4))
        elif m := CLOCK_RE.match(line):
            clocks.append((float(m.group(1)), float(m.group(2))))
        elif m := COURANT_RE.match(line):
            courant = max(courant, float(m.group(2)))
        elif "FOAM FATAL" in line:
            fatal = True
    for f in fields.values():
        f["per_step"] = f["iterations"] / steps if steps else None
    # Older logs lack "PIMPLE: iteration" when nOuterCorrectors is 1.
    outer_per_step = (min(outer) if outer and min(outer) > 0 else (1 if steps else 0))
    res = {"steps": steps, "outer_per_step": outer_per_step, "fields": fields, "fatal": fatal,
           "max_courant": courant}
    if clocks:
        res.update(first_step_exec_s=clocks[0][0], first_step_clock_s=clocks[0][1],
                   last_exec_s=clocks[-1][0], last_clock_s=clocks[-1][1],
                   loop_wall_s=clocks[-1][1] - clocks[0][1] if len(clocks) > 1 else None,
                   loop_cpu_s=clocks[-1][0] - clocks[0][0] if len(clocks) > 1 else None)
    return res


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def add_case_arguments(p: argparse.ArgumentParser) -> None:
    """The case options shared with run.py."""
    p.add_argument("--cells", type=int, default=64, help="cells per edge N (N^3 cells; default 64)")
    p.add_argument("--steps", type=int, default=10, help="time steps (default 10)")
    p.add_argument("--outer", type=int, default=3, help="PIMPLE outer iterations per step (default 3)")
    p.add_argument("--correctors", type=int, default=2, help="pressure correctors per outer iteration (default 2)")
    p.add_argument("--re", type=float, default=100.0, help="Reynolds number U L / nu (default 100: nu = 0.01)")
    p.add_argument("--courant", type=float, default=0.5, help="lid Courant number; dt = Co h / U (default 0.5)")
    p.add_argument("--dt", type=float, help="time step, overriding --courant")
    p.add_argument("--p-solver", choices=sorted(P_SOLVERS), default="gamg",
                   help="pressure solver (default gamg)")
    p.add_argument("--decomposition", choices=["simple", "hierarchical"], default="simple",
                   help="decomposePar method for more than one rank: simple, n = (1 1 R) (default), "
                        "or hierarchical, R in three near-equal factors (Debian's build has no scotch/metis)")


def case_from_args(a: argparse.Namespace, ranks: int) -> CavityCase:
    return CavityCase(cells=a.cells, steps=a.steps, outer=a.outer, correctors=a.correctors, re=a.re,
                      courant=a.courant, dt=a.dt, ranks=ranks, decomposition=a.decomposition,
                      p_solver=a.p_solver)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case_dir", help="directory to write the case into")
    add_case_arguments(p)
    p.add_argument("--ranks", type=int, default=1, help="ranks to decompose for (default 1)")
    p.add_argument("--mesh", action="store_true", help="also run blockMesh (and decomposePar)")
    p.add_argument("--run", action="store_true", help="also run pimpleFoam once (implies --mesh)")
    a = p.parse_args(argv)
    c = case_from_args(a, a.ranks)
    try:
        root = write_case(a.case_dir, c)
        print(f"wrote {root}: {c.n_cells} cells, dt {c.time_step:g}, {c.steps} steps x {c.outer} outer")
        if a.mesh or a.run:
            env = openfoam_env()
            mesh(root, c, env)
            print(f"meshed with OpenFOAM {version(env)}")
        if a.run:
            sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
            import harness
            r = harness.run_command(solver_command(c), name="pimpleFoam", ranks=c.ranks, cwd=root,
                                    env=env, log=root / "log.pimpleFoam")
            info = parse_log(r.log)
            print(f"pimpleFoam: {r.wall_s:.2f} s wall, {r.peak_rss_bytes / 2**20:.1f} MiB peak RSS "
                  f"(sum over {c.ranks} rank(s)), {info['steps']} steps x {info['outer_per_step']} outer, "
                  f"p iterations per step {info['fields'].get('p', {}).get('per_step')}")
    except (OpenFOAMError, ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
