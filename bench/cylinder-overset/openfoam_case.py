#!/usr/bin/python3
"""Generate (and optionally mesh and run) the OpenFOAM v1912 overset cylinder at Re = 100.

The case of ../../../shared/PEER-BASELINE.md, point for point the one oversea
runs from ``cases/bench/cylinder-overset-peer.yaml``:

* cylinder O-grid (the case's own blockMesh): r in [0.5, 1.5], 128 cells
  around x 40 radial, first cell 0.006, geometric radial layers; blockMesh
  builds it from 4 quarter-annulus blocks with arc edges (32 cells around
  each) and radial simpleGrading = last/first cell = r^39, with r the ratio
  that makes 40 layers from 0.006 fill the gap exactly (10.81), solved as
  oversea's circle-o-grid solves it; 5 120 cells; patches ``oversetPatch``
  (overset; first, as v1912 asks of the master overset patch), ``cylinder``
  (wall), ``frontAndBack`` (empty);
* background (``backgroundMesh/``): x in [-15, 30], y in [-15, 15], 220 x 110 cells, a uniform
  core of 156 x 62 cells over [-2.5, 10] x [-2.5, 2.5] and geometric growth
  outside it, as oversea's cartesian-box ``kind: core`` spacing makes it:
  the outer cells split between the two sides so both grow by (nearly) the
  same ratio r, the k-th cell out from the core being h r^k.  blockMesh gets
  a 3 x 3 multi-block whose side blocks have simpleGrading
  last/first = r^(m-1) (m cells) -- the same points, to round-off;
  24 200 cells; patches ``inlet`` (x = -15), ``outlet`` (x = 30),
  ``bottom``, ``top`` (y = -15, 15; symmetryPlane), ``frontAndBack`` (empty);
* ``mergeMeshes`` adds the background to the O-grid, ``topoSet`` selects
  the background cells (regionToCell from a point in it) and the rest, and
  ``setFields`` writes ``zoneID`` = 0 / 1 from them, as the overPimpleDyMFoam
  tutorials do; z in [-0.05, 0.05], one cell (2-D);
* overPimpleDyMFoam, laminar, nu = 0.01; inlet U = (1 0 0); outlet p = 0 with
  inletOutlet U; cylinder no-slip; backward (BDF2), dt = 0.02; PIMPLE with
  1 outer iteration, 2 correctors, momentum predictor; Gauss linearUpwind
  grad(U); p by PBiCGStab+DILU to 1e-6 with relTol 0.01 (pFinal relTol 0),
  U by PBiCGStab+DILU to 1e-6 (relTol 0.01, UFinal 0); oversetAdjustPhi on;
  inverseDistance stencil;
* the stencil (``--stencil``): ``static`` -- dynamicOversetFvMesh with an
  empty motion-solver list, so the mesh never moves and hole cutting and
  donor search run once; ``shipped`` -- as the tutorials ship it, a
  displacementLaplacian motion solver (zero displacement), which moves the
  points every step and so rebuilds the stencil every step;
* symmetry breaking (``--kick``): ``spin`` -- the peer's way, the cylinder
  turning at omega = 0.5 rad/s (surface speed 0.25 U) for t < 5; or
  ``vortex`` -- oversea's way, the same Lamb-Oseen-like vortex oversea adds
  to the initial field (flow.initial_vortex), written cell by cell into 0/U
  from the cell centres (``postProcess -func writeCellCentres``);
* forceCoeffs every step (Aref = D x span = 0.1, lRef = D = 1, U = 1);
  no field output (writeInterval past the end).

Debian's package has no RunFunctions/wmake: the utilities are run by hand
(``mesh``).  ``parse_force_coefficients`` reads forceCoeffs' output and
``shedding_statistics`` applies oversea's rules (src/sim/CylinderMetrics.cpp:
upward zero crossings of Cl - mean, whole periods only) to it.

Example::

    /usr/bin/python3 bench/cylinder-overset/openfoam_case.py /tmp/cyl --steps 20 --run
"""

from __future__ import annotations

import argparse
import bisect
import math
import os
import re
import shutil
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

HERE = Path(__file__).resolve().parent
BENCH = HERE.parent

# The environment, utility-running and log-parsing helpers are the cavity
# benchmark's (loaded under another name: both modules are openfoam_case.py).
sys.path.insert(0, str(BENCH))
import harness  # noqa: E402  (bench/ is not a package)

cavity = harness.load_module(BENCH / "cavity3d" / "openfoam_case.py", "cavity3d_openfoam_case")
OpenFOAMError = cavity.OpenFOAMError
parse_log = cavity.parse_log
version = cavity.version
utility = cavity.utility


TOOLS = ("blockMesh", "mergeMeshes", "topoSet", "setFields", "postProcess", "decomposePar",
         "overPimpleDyMFoam")


def openfoam_env() -> dict:
    """The cavity benchmark's environment, checked for the overset tools too."""
    env = cavity.openfoam_env()
    for tool in TOOLS:
        if shutil.which(tool, path=env.get("PATH")) is None:
            raise OpenFOAMError(f"{tool} not found: run apt-get install -y openfoam")
    return env


# --------------------------------------------------------------------------
# Point distributions, computed as oversea's generators compute them
# --------------------------------------------------------------------------

def _bisect(f, lo: float, hi: float, iterations: int = 200) -> float:
    """The root of the increasing function f in [lo, hi] (f(lo) < 0 <= f(hi))."""
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if hi - lo <= 4 * sys.float_info.epsilon * hi:
            break
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def layer_ratio(length: float, first: float, n: int) -> float:
    """Ratio r of n layers first, first r, ..., first r^(n-1) summing to length
    (grids/WallClustering.cpp, clustering_by_count)."""
    if n == 1:
        return 1.0

    def excess(r):
        s, h = 0.0, first
        for _ in range(n):
            s += h
            h *= r
        return s - length
    if excess(1.0) < 0:
        return _bisect(excess, 1.0, (length / first) ** (1.0 / (n - 1)) * (1 + 1e-12))
    return _bisect(excess, 0.0, 1.0)


def side_ratio(width: float, h: float, m: int) -> float:
    """Ratio r of m cells h r, h r^2, ..., h r^m filling width (grids/CartesianBox.cpp)."""
    def excess(r):
        s, c = 0.0, h
        for _ in range(m):
            c *= r
            s += c
        return s - width
    r = _bisect(excess, 0.0, max(1.0, (width / h) ** (1.0 / m)) * (1 + 1e-12))
    return 1.0 if abs(r - 1) < 1e-10 else r


@dataclass
class CoreAxis:
    """One direction of the background: `core` spacing of oversea's cartesian-box."""

    lo: float
    hi: float
    cells: int
    core_from: float
    core_to: float
    core_cells: int
    n_min: int = 0          # cells between lo and core_from
    n_max: int = 0          # cells between core_to and hi
    r_min: float = 1.0      # their growth ratios away from the core
    r_max: float = 1.0

    def __post_init__(self):
        h = self.h
        left, right = self.core_from - self.lo, self.hi - self.core_to
        outer = self.cells - self.core_cells
        if left <= 0 or right <= 0 or outer < 2:
            raise ValueError("this case needs a core strictly inside the box with cells on both sides")

        def ratios(k):
            return side_ratio(left, h, k), side_ratio(right, h, outer - k)
        a, b = 1, outer - 1   # the first k whose min-side ratio no longer exceeds the max side's
        while a < b:
            mid = (a + b) // 2
            rl, rr = ratios(mid)
            if rl <= rr:
                b = mid
            else:
                a = mid + 1

        def mismatch(k):
            rl, rr = ratios(k)
            return abs(math.log(rl / rr))
        k = a
        if k > 1 and mismatch(k - 1) < mismatch(k):
            k -= 1
        self.n_min, self.n_max = k, outer - k
        self.r_min, self.r_max = ratios(k)

    @property
    def h(self) -> float:
        return (self.core_to - self.core_from) / self.core_cells

    def blocks(self) -> list[tuple[float, float, int, float]]:
        """(start, end, cells, blockMesh expansion last/first along +axis) of the 3 blocks."""
        return [(self.lo, self.core_from, self.n_min, self.r_min ** -(self.n_min - 1)),
                (self.core_from, self.core_to, self.core_cells, 1.0),
                (self.core_to, self.hi, self.n_max, self.r_max ** (self.n_max - 1))]

    def nodes(self) -> list[float]:
        """Every node coordinate, lo to hi (for checks against a mesh)."""
        h = self.h
        left = [self.core_from]
        c = h
        for _ in range(self.n_min):
            c *= self.r_min
            left.append(left[-1] - c)
        left[-1] = self.lo
        core = [self.core_from + (self.core_to - self.core_from) * i / self.core_cells
                for i in range(1, self.core_cells)]
        right = [self.core_to]
        c = h
        for _ in range(self.n_max):
            c *= self.r_max
            right.append(right[-1] + c)
        right[-1] = self.hi
        return left[::-1] + core + right

    def describe(self) -> dict:
        return {"range": [self.lo, self.hi], "cells": self.cells, "core": [self.core_from, self.core_to],
                "core_cells": self.core_cells, "h": self.h, "cells_to_min": self.n_min,
                "ratio_to_min": self.r_min, "cells_to_max": self.n_max, "ratio_to_max": self.r_max}


@dataclass
class CylinderCase:
    """Parameters of the overset cylinder; the grid numbers are the peer's."""

    steps: int = 300
    dt: float = 0.02
    nu: float = 0.01
    speed: float = 1.0
    diameter: float = 1.0
    outer_radius: float = 1.5
    n_around: int = 128
    n_radial: int = 40
    first_cell: float = 0.006
    span: float = 0.1
    correctors: int = 2
    outer: int = 1
    tolerance: float = 1e-6
    rel_tol: float = 0.01
    ranks: int = 1
    stencil: str = "static"     # static | shipped
    kick: str = "spin"          # spin | vortex
    spin_omega: float = 0.5     # rad/s, for t < spin_until
    spin_until: float = 5.0
    # oversea's flow.initial_vortex of cases/bench/cylinder-overset-peer.yaml
    vortex_centre: tuple = (1.5, 0.3)
    vortex_circulation: float = 0.5
    vortex_core_radius: float = 0.3
    forces: bool = True
    x_axis: CoreAxis = field(default_factory=lambda: CoreAxis(-15.0, 30.0, 220, -2.5, 10.0, 156))
    y_axis: CoreAxis = field(default_factory=lambda: CoreAxis(-15.0, 15.0, 110, -2.5, 2.5, 62))

    @property
    def radius(self) -> float:
        return 0.5 * self.diameter

    @property
    def radial_ratio(self) -> float:
        return layer_ratio(self.outer_radius - self.radius, self.first_cell, self.n_radial)

    @property
    def radial_expansion(self) -> float:
        """Last over first radial layer: blockMesh's grading of the O-grid blocks."""
        return self.radial_ratio ** (self.n_radial - 1)

    @property
    def n_cells_cylinder(self) -> int:
        return self.n_around * self.n_radial

    @property
    def n_cells_background(self) -> int:
        return self.x_axis.cells * self.y_axis.cells

    @property
    def n_cells(self) -> int:
        return self.n_cells_cylinder + self.n_cells_background

    @property
    def end_time(self) -> float:
        return self.steps * self.dt

    def describe(self) -> dict:
        return {"cells": self.n_cells, "cells_cylinder": self.n_cells_cylinder,
                "cells_background": self.n_cells_background, "steps": self.steps, "dt": self.dt,
                "end_time": self.end_time, "nu": self.nu, "re": self.speed * self.diameter / self.nu,
                "outer_iterations": self.outer, "pressure_correctors": self.correctors,
                "o_grid": {"r": [self.radius, self.outer_radius], "around": self.n_around,
                           "radial": self.n_radial, "first_cell": self.first_cell,
                           "radial_ratio": self.radial_ratio,
                           "radial_expansion": self.radial_expansion},
                "background_x": self.x_axis.describe(), "background_y": self.y_axis.describe(),
                "span": self.span, "ranks": self.ranks, "stencil": self.stencil,
                "kick": self.kick, "time_scheme": "backward",
                "convection": "Gauss linearUpwind grad(U)",
                "p_solver": "PBiCGStab+DILU", "tolerance": self.tolerance, "rel_tol": self.rel_tol}


# --------------------------------------------------------------------------
# Case files
# --------------------------------------------------------------------------

def _file(root: Path, rel: str, cls: str, body: str) -> None:
    cavity.write_foam_file(root, rel, cls, body, "bench/cylinder-overset/openfoam_case.py")


def _v(p) -> str:
    return "(" + " ".join(repr(float(x)) for x in p) + ")"


def background_block_mesh(c: CylinderCase) -> str:
    """blockMeshDict of the background: 3 x 3 blocks, vertex (i, j, k) = i + 4 j + 16 k."""
    xb, yb = c.x_axis.blocks(), c.y_axis.blocks()
    xs = [xb[0][0]] + [b[1] for b in xb]
    ys = [yb[0][0]] + [b[1] for b in yb]
    z0, z1 = -0.5 * c.span, 0.5 * c.span

    def v(i, j, k):
        return i + 4 * j + 16 * k
    verts = [_v((xs[i], ys[j], (z0, z1)[k])) for k in range(2) for j in range(4) for i in range(4)]
    blocks = []
    for j in range(3):
        for i in range(3):
            hexv = [v(i, j, 0), v(i + 1, j, 0), v(i + 1, j + 1, 0), v(i, j + 1, 0),
                    v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1)]
            blocks.append(f"    hex ({' '.join(map(str, hexv))}) ({xb[i][2]} {yb[j][2]} 1) "
                          f"simpleGrading ({xb[i][3]!r} {yb[j][3]!r} 1)")
    # Faces listed outward by the right-hand rule.
    inlet = [(v(0, j, 0), v(0, j, 1), v(0, j + 1, 1), v(0, j + 1, 0)) for j in range(3)]
    outlet = [(v(3, j, 0), v(3, j + 1, 0), v(3, j + 1, 1), v(3, j, 1)) for j in range(3)]
    bottom = [(v(i, 0, 0), v(i + 1, 0, 0), v(i + 1, 0, 1), v(i, 0, 1)) for i in range(3)]
    top = [(v(i, 3, 0), v(i, 3, 1), v(i + 1, 3, 1), v(i + 1, 3, 0)) for i in range(3)]
    back = [(v(i, j, 0), v(i, j + 1, 0), v(i + 1, j + 1, 0), v(i + 1, j, 0))
            for j in range(3) for i in range(3)]
    front = [(v(i, j, 1), v(i + 1, j, 1), v(i + 1, j + 1, 1), v(i, j + 1, 1))
             for j in range(3) for i in range(3)]

    def faces(fs):
        return "\n".join(f"            ({' '.join(map(str, f))})" for f in fs)
    return f"""
// x: {c.x_axis.n_min} cells growing by {c.x_axis.r_min!r} toward x = {c.x_axis.lo}, a core of
// {c.x_axis.core_cells} cells of {c.x_axis.h!r}, {c.x_axis.n_max} growing by {c.x_axis.r_max!r}
// toward x = {c.x_axis.hi}; y likewise ({c.y_axis.n_min} / {c.y_axis.core_cells} / {c.y_axis.n_max},
// ratios {c.y_axis.r_min!r} / {c.y_axis.r_max!r}). The ratios are those of oversea's
// cartesian-box `kind: core` spacing; grading = last/first cell of a block along +axis.
scale   1;

vertices
(
{chr(10).join('    ' + p for p in verts)}
);

blocks
(
{chr(10).join(blocks)}
);

edges
(
);

boundary
(
    inlet
    {{
        type patch;
        faces
        (
{faces(inlet)}
        );
    }}
    outlet
    {{
        type patch;
        faces
        (
{faces(outlet)}
        );
    }}
    bottom      // a symmetryPlane must be planar: one patch per side
    {{
        type symmetryPlane;
        faces
        (
{faces(bottom)}
        );
    }}
    top
    {{
        type symmetryPlane;
        faces
        (
{faces(top)}
        );
    }}
    frontAndBack
    {{
        type empty;
        faces
        (
{faces(back + front)}
        );
    }}
);

mergePatchPairs
(
);
"""


def cylinder_block_mesh(c: CylinderCase) -> str:
    """blockMeshDict of the O-grid: 4 quarter annuli, vertex (a, rho, k) = a + 4 rho + 8 k
    at angle a * 90 degrees, radius (inner, outer)[rho], z (back, front)[k]."""
    z0, z1 = -0.5 * c.span, 0.5 * c.span
    radii = (c.radius, c.outer_radius)

    def v(a, rho, k):
        return a % 4 + 4 * rho + 8 * k

    def point(theta, rho, k):
        return _v((radii[rho] * math.cos(theta), radii[rho] * math.sin(theta), (z0, z1)[k]))
    verts = [point(a * math.pi / 2, rho, k) for k in range(2) for rho in range(2) for a in range(4)]
    per_block = c.n_around // 4
    blocks, arcs = [], []
    for a in range(4):
        hexv = [v(a, 0, 0), v(a, 1, 0), v(a + 1, 1, 0), v(a + 1, 0, 0),
                v(a, 0, 1), v(a, 1, 1), v(a + 1, 1, 1), v(a + 1, 0, 1)]
        blocks.append(f"    hex ({' '.join(map(str, hexv))}) ({c.n_radial} {per_block} 1) "
                      f"simpleGrading ({c.radial_expansion!r} 1 1)")
        for rho in range(2):
            for k in range(2):
                arcs.append(f"    arc {v(a, rho, k)} {v(a + 1, rho, k)} "
                            f"{point((a + 0.5) * math.pi / 2, rho, k)}")
    wall = [(v(a, 0, 0), v(a, 0, 1), v(a + 1, 0, 1), v(a + 1, 0, 0)) for a in range(4)]
    outer = [(v(a, 1, 0), v(a + 1, 1, 0), v(a + 1, 1, 1), v(a, 1, 1)) for a in range(4)]
    back = [(v(a, 0, 0), v(a + 1, 0, 0), v(a + 1, 1, 0), v(a, 1, 0)) for a in range(4)]
    front = [(v(a, 0, 1), v(a, 1, 1), v(a + 1, 1, 1), v(a + 1, 0, 1)) for a in range(4)]

    def faces(fs):
        return "\n".join(f"            ({' '.join(map(str, f))})" for f in fs)
    return f"""
// {c.n_around} x {c.n_radial} cells, r in [{c.radius}, {c.outer_radius}], first layer {c.first_cell},
// radial ratio {c.radial_ratio!r} (grading last/first = {c.radial_expansion!r}), as oversea's
// circle-o-grid with n_radial = {c.n_radial} solves it.
scale   1;

vertices
(
{chr(10).join('    ' + p for p in verts)}
);

blocks
(
{chr(10).join(blocks)}
);

edges
(
{chr(10).join(arcs)}
);

boundary
(
    oversetPatch    // first: v1912 wants the master overset patch first
    {{
        type overset;
        faces
        (
{faces(outer)}
        );
    }}
    cylinder
    {{
        type wall;
        faces
        (
{faces(wall)}
        );
    }}
    frontAndBack
    {{
        type empty;
        faces
        (
{faces(back + front)}
        );
    }}
);

mergePatchPairs
(
);
"""


def control_dict(c: CylinderCase, with_functions: bool) -> str:
    functions = ""
    if with_functions and c.forces:
        functions = f"""
functions
{{
    forceCoeffs
    {{
        type            forceCoeffs;
        libs            ("libforces.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        patches         (cylinder);
        rho             rhoInf;
        rhoInf          1;
        CofR            (0 0 0);
        liftDir         (0 1 0);
        dragDir         (1 0 0);
        pitchAxis       (0 0 1);
        magUInf         {c.speed!r};
        lRef            {c.diameter!r};
        Aref            {c.diameter * c.span!r};   // D x span
    }}
}}
"""
    return f"""
libs            (overset fvMotionSolvers);
application     overPimpleDyMFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {c.end_time!r};
deltaT          {c.dt!r};
writeControl    timeStep;
writeInterval   {c.steps + 1000};   // never: no field output inside the measured run
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   12;
runTimeModifiable false;
adjustTimeStep  no;
{functions}"""


def write_case(root: str | os.PathLike, c: CylinderCase) -> Path:
    """Write both meshes' dictionaries and the case under ``root`` (old meshes removed)."""
    if c.stencil not in ("static", "shipped"):
        raise ValueError("stencil must be static or shipped")
    if c.kick not in ("spin", "vortex"):
        raise ValueError("kick must be spin or vortex")
    if c.n_around % 4:
        raise ValueError("n_around must be a multiple of 4 (four O-grid blocks)")
    root = Path(root)
    for d in ["constant/polyMesh", "backgroundMesh/constant/polyMesh", "0", "postProcessing"] + \
            [p.name for p in root.glob("processor*")]:
        shutil.rmtree(root / d, ignore_errors=True)
    # The O-grid is the master mesh of mergeMeshes, so that its overset patch
    # is the first patch of the merged mesh; the background is added to it.
    bg = root / "backgroundMesh"
    _file(bg, "system/blockMeshDict", "dictionary", background_block_mesh(c))
    _file(bg, "system/controlDict", "dictionary", control_dict(c, with_functions=False))
    _file(bg, "system/fvSchemes", "dictionary", FV_SCHEMES)
    _file(bg, "system/fvSolution", "dictionary", "")
    _file(root, "system/blockMeshDict", "dictionary", cylinder_block_mesh(c))
    _file(root, "system/controlDict", "dictionary", control_dict(c, with_functions=True))
    _file(root, "system/fvSchemes", "dictionary", FV_SCHEMES)
    _file(root, "system/fvSolution", "dictionary", fv_solution(c))
    _file(root, "system/topoSetDict", "dictionary", f"""
actions
(
    {{
        name    background;     // the cells connected to a point of the background
        type    cellSet;
        action  new;
        source  regionToCell;
        insidePoints ({_v((0.5 * (c.x_axis.lo + c.x_axis.core_from), 0.0, 0.0))});
    }}
    {{
        name    cylinder;       // the others: the O-grid
        type    cellSet;
        action  new;
        source  cellToCell;
        set     background;
    }}
    {{
        name    cylinder;
        type    cellSet;
        action  invert;
    }}
);
""")
    _file(root, "system/setFieldsDict", "dictionary", """
defaultFieldValues
(
    volScalarFieldValue zoneID 123
);

regions
(
    cellToCell { set background; fieldValues ( volScalarFieldValue zoneID 0 ); }
    cellToCell { set cylinder;   fieldValues ( volScalarFieldValue zoneID 1 ); }
);
""")
    _file(root, "system/decomposeParDict", "dictionary", f"""
numberOfSubdomains {max(c.ranks, 1)};
method          simple;
coeffs
{{
    n           ({max(c.ranks, 1)} 1 1);
    delta       0.001;
}}
""")
    _file(root, "constant/transportProperties", "dictionary", f"""
transportModel  Newtonian;
nu              {c.nu!r};   // U D / Re: U = {c.speed}, D = {c.diameter}, Re = {c.speed * c.diameter / c.nu:g}
""")
    _file(root, "constant/turbulenceProperties", "dictionary", "simulationType laminar;")
    if c.stencil == "static":
        dyn = """
dynamicFvMesh   dynamicOversetFvMesh;

// No motion solver: the points never move, so the stencil (hole cutting and
// donor search) is built once and never rebuilt.
solvers
{
}
"""
    else:
        dyn = """
dynamicFvMesh   dynamicOversetFvMesh;

// As the tutorials ship it: a motion solver, here with zero displacement,
// which moves the points every step and so rebuilds the stencil every step.
motionSolverLibs (fvMotionSolvers);
solver          displacementLaplacian;
displacementLaplacianCoeffs
{
    diffusivity     uniform 1;
}
"""
    _file(root, "constant/dynamicMeshDict", "dictionary", dyn)
    write_fields(root, c)
    return root


FV_SCHEMES = """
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
oversetInterpolation { method inverseDistance; }
fluxRequired    { default no; pcorr; p; }
"""


def fv_solution(c: CylinderCase) -> str:
    return f"""
solvers
{{
    p
    {{
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       {c.tolerance!r};
        relTol          {c.rel_tol!r};
    }}
    pFinal
    {{
        $p;
        relTol          0;
    }}
    "pcorr.*"
    {{
        solver          PBiCGStab;
        preconditioner  DILU;
        tolerance       {c.tolerance!r};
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
    cellDisplacement    // only the shipped stencil's motion solver uses it
    {{
        solver          PCG;
        preconditioner  DIC;
        tolerance       1e-06;
        relTol          0;
        maxIter         100;
    }}
}}

PIMPLE
{{
    momentumPredictor   yes;
    correctPhi          no;
    oversetAdjustPhi    yes;
    nOuterCorrectors    {c.outer};
    nCorrectors         {c.correctors};
    nNonOrthogonalCorrectors 0;
    ddtCorr             yes;
}}

relaxationFactors
{{
    equations {{ ".*" 1; }}
}}
"""


def write_fields(root: Path, c: CylinderCase, internal_u: Optional[str] = None) -> None:
    """0/U, 0/p, 0/zoneID (and 0/pointDisplacement for the shipped stencil)."""
    u = f"({c.speed!r} 0 0)"
    if c.kick == "spin":
        # Spin for t < spin_until, then stop (within one step).
        omega = (f"table ((0 {c.spin_omega!r}) ({c.spin_until!r} {c.spin_omega!r}) "
                 f"({c.spin_until + c.dt!r} 0) (1e9 0))")
        wall = f"""    cylinder
    {{
        type            rotatingWallVelocity;
        origin          (0 0 0);
        axis            (0 0 1);
        omega           {omega};
        value           uniform (0 0 0);
    }}"""
    else:
        wall = "    cylinder { type noSlip; }"
    constraints = """    frontAndBack { type empty; }
    bottom       { type symmetryPlane; }
    top          { type symmetryPlane; }
    oversetPatch { type overset; }"""
    _file(root, "0/U", "volVectorField", f"""
dimensions      [0 1 -1 0 0 0 0];
internalField   {internal_u or 'uniform ' + u};
boundaryField
{{
{constraints}
    inlet  {{ type fixedValue; value uniform {u}; }}
    outlet {{ type inletOutlet; inletValue uniform (0 0 0); value uniform {u}; }}
{wall}
}}
""")
    _file(root, "0/p", "volScalarField", f"""
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
{constraints}
    inlet    {{ type zeroGradient; }}
    outlet   {{ type fixedValue; value uniform 0; }}
    cylinder {{ type zeroGradient; }}
}}
""")
    _file(root, "0/zoneID", "volScalarField", f"""
dimensions      [0 0 0 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
{constraints}
    inlet    {{ type zeroGradient; }}
    outlet   {{ type zeroGradient; }}
    cylinder {{ type zeroGradient; }}
}}
""")
    if c.stencil == "shipped":
        _file(root, "0/pointDisplacement", "pointVectorField", """
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    frontAndBack { type empty; }
    bottom       { type symmetryPlane; }
    top          { type symmetryPlane; }
    oversetPatch { patchType overset; type zeroGradient; }
    inlet        { type uniformFixedValue; uniformValue (0 0 0); }
    outlet       { type uniformFixedValue; uniformValue (0 0 0); }
    cylinder     { type uniformFixedValue; uniformValue (0 0 0); }
}
""")


# --------------------------------------------------------------------------
# Meshing
# --------------------------------------------------------------------------

_VECTOR = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s+([^\s()]+)\s*\)")


def read_vector_list(path: Path, key: str = "internalField") -> list[tuple[float, float, float]]:
    """The vectors of an ascii `nonuniform List<vector>` entry (or of a points file)."""
    text = path.read_text()
    start = text.find(key) if key else 0
    if start < 0:
        raise OpenFOAMError(f"{path}: no {key}")
    m = re.compile(r"(\d+)\s*\(").search(text, start)
    if not m:
        raise OpenFOAMError(f"{path}: no list after {key}")
    n = int(m.group(1))
    out = [(float(a), float(b), float(c)) for a, b, c in _VECTOR.findall(text, m.end(), len(text))[:n]]
    if len(out) != n:
        raise OpenFOAMError(f"{path}: expected {n} vectors, read {len(out)}")
    return out


def vortex_velocity(c: CylinderCase, x: float, y: float) -> tuple[float, float]:
    """oversea's InitialVortex (src/sim/FlowCase.cpp) added to the free stream."""
    dx, dy = x - c.vortex_centre[0], y - c.vortex_centre[1]
    r2 = dx * dx + dy * dy
    if r2 < 1e-300:
        return c.speed, 0.0
    k = c.vortex_circulation / (2 * math.pi * r2) * (1 - math.exp(-r2 / c.vortex_core_radius ** 2))
    return c.speed - dy * k, dx * k


def mesh(root: str | os.PathLike, c: CylinderCase, env: dict) -> dict:
    """blockMesh both grids, mergeMeshes, topoSet, setFields (zoneID), the vortex
    if asked for, decomposePar for more than one rank. Returns mesh facts."""
    root = Path(root)
    utility(root / "backgroundMesh", env, "blockMesh")
    utility(root, env, "blockMesh")
    facts = check_mesh_points(root, c)
    utility(root, env, "mergeMeshes", ".", "backgroundMesh", "-overwrite")
    utility(root, env, "topoSet")
    utility(root, env, "setFields")
    if c.kick == "vortex":
        utility(root, env, "postProcess", "-func", "writeCellCentres", "-time", "0")
        centres = read_vector_list(root / "0" / "C")
        values = [vortex_velocity(c, x, y) for x, y, _ in centres]
        body = f"nonuniform List<vector>\n{len(values)}\n(\n" + \
            "\n".join(f"({u!r} {v!r} 0)" for u, v in values) + "\n)"
        write_fields(root, c, internal_u=body)
        for f in ("C", "Cx", "Cy", "Cz", "V"):
            (root / "0" / f).unlink(missing_ok=True)
        # write_fields rewrote zoneID: set it again.
        utility(root, env, "setFields")
    if c.ranks > 1:
        utility(root, env, "decomposePar", "-force")
    return facts


def check_mesh_points(root: Path, c: CylinderCase) -> dict:
    """Compare blockMesh's points (before merging) with oversea's distributions:
    the background's x and y node lines, the O-grid's radii and angles. Raises
    if any point is more than 1e-9 (relative) away."""
    og = read_vector_list(root / "constant" / "polyMesh" / "points", key="")
    bg = read_vector_list(root / "backgroundMesh" / "constant" / "polyMesh" / "points", key="")
    xs_expected, ys_expected = c.x_axis.nodes(), c.y_axis.nodes()
    radial = [c.radius]
    h = c.first_cell
    for _ in range(c.n_radial):
        radial.append(radial[-1] + h)
        h *= c.radial_ratio
    radial[-1] = c.outer_radius
    n_bg, n_og = len(xs_expected) * len(ys_expected) * 2, c.n_around * (c.n_radial + 1) * 2
    if len(bg) != n_bg or len(og) != n_og:
        raise OpenFOAMError(f"blockMesh made {len(bg)} background and {len(og)} O-grid points; "
                            f"expected {n_bg} and {n_og}")

    def worst(values, expected, scale):
        ex = sorted(expected)
        err = 0.0
        for v in values:
            k = bisect.bisect_left(ex, v)
            err = max(err, min(abs(v - ex[j]) for j in (k - 1, k) if 0 <= j < len(ex)))
        return err / scale
    ex = worst([p[0] for p in bg], xs_expected, c.x_axis.hi - c.x_axis.lo)
    ey = worst([p[1] for p in bg], ys_expected, c.y_axis.hi - c.y_axis.lo)
    er = worst([math.hypot(p[0], p[1]) for p in og], radial, c.outer_radius)
    angles = [(2 * math.pi * i / c.n_around) for i in range(c.n_around + 1)]
    ea = worst([math.atan2(p[1], p[0]) % (2 * math.pi) for p in og], angles, 2 * math.pi)
    facts = {"points": len(bg) + len(og), "max_rel_dev_background_x": ex, "max_rel_dev_background_y": ey,
             "max_rel_dev_o_grid_radius": er, "max_rel_dev_o_grid_angle": ea}
    if max(ex, ey, er, ea) > 1e-9:
        raise OpenFOAMError(f"blockMesh points differ from oversea's distribution: {facts}")
    return facts


def solver_command(c: CylinderCase) -> list[str]:
    """overPimpleDyMFoam's command line, without the mpirun prefix."""
    return ["overPimpleDyMFoam", "-parallel"] if c.ranks > 1 else ["overPimpleDyMFoam"]


# --------------------------------------------------------------------------
# Forces and shedding statistics
# --------------------------------------------------------------------------

def parse_force_coefficients(root: str | os.PathLike) -> tuple[list[float], list[float], list[float]]:
    """(t, Cd, Cl) from forceCoeffs' output under postProcessing/forceCoeffs/0
    (v1912: coefficient.dat; older names accepted). Restarted files are joined."""
    d = Path(root) / "postProcessing" / "forceCoeffs"
    files = sorted(d.glob("*/coefficient*.dat")) or sorted(d.glob("*/forceCoeffs*.dat"))
    if not files:
        raise OpenFOAMError(f"no forceCoeffs output under {d}")
    t, cd, cl = [], [], []
    for f in files:
        cols = None
        for line in f.read_text().splitlines():
            if line.startswith("#"):
                names = line[1:].split()
                if names and names[0] == "Time":
                    cols = names
                continue
            if not line.strip() or cols is None:
                continue
            vals = line.split()
            t.append(float(vals[cols.index("Time")]))
            cd.append(float(vals[cols.index("Cd")]))
            cl.append(float(vals[cols.index("Cl")]))
    return t, cd, cl


def shedding_statistics(t: list[float], cd: list[float], cl: list[float], t_start: float,
                        diameter: float = 1.0, speed: float = 1.0) -> Optional[dict]:
    """Mean Cd, Cl amplitude (half peak-to-peak), Cl rms and St = f D / U over
    whole periods between the first and last upward crossings of Cl's mean
    after t_start: oversea's shedding_statistics (src/sim/CylinderMetrics.cpp).
    None with fewer than two periods."""
    rows = [(a, b, c) for a, b, c in zip(t, cd, cl) if a >= t_start]
    if len(rows) < 4:
        return None
    mean_l = sum(r[2] for r in rows) / len(rows)
    crossings = []
    for (t0, _, l0), (t1, _, l1) in zip(rows, rows[1:]):
        a, b = l0 - mean_l, l1 - mean_l
        if a < 0 <= b:
            crossings.append(t0 - a * (t1 - t0) / (b - a))
    if len(crossings) < 3:
        return None
    c0, c1 = crossings[0], crossings[-1]
    periods = len(crossings) - 1
    period = (c1 - c0) / periods
    sum_d = sum_l2 = weight = 0.0
    lo, hi = math.inf, -math.inf
    for (ta, _, _), (tb, db, lb) in zip(rows, rows[1:]):
        if tb < c0 or tb > c1:
            continue
        dt = tb - ta
        sum_d += dt * db
        sum_l2 += dt * (lb - mean_l) ** 2
        weight += dt
        lo, hi = min(lo, lb), max(hi, lb)
    return {"cd_mean": sum_d / weight, "cl_amplitude": 0.5 * (hi - lo),
            "cl_rms": math.sqrt(sum_l2 / weight), "strouhal": diameter / (period * speed),
            "periods": periods, "window": [c0, c1]}


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def add_case_arguments(p: argparse.ArgumentParser) -> None:
    """The case options shared with run.py."""
    p.add_argument("--dt", type=float, default=0.02,
                   help="time step (default 0.02: max Courant number ~1.1, in the O-grid)")
    p.add_argument("--kick", choices=["spin", "vortex"], default="spin",
                   help="how OpenFOAM breaks the symmetry: spin, the peer's (cylinder at 0.5 rad/s "
                        "for t < 5; default), or vortex, oversea's initial vortex")


def case_from_args(a: argparse.Namespace, ranks: int, steps: int, stencil: str) -> CylinderCase:
    return CylinderCase(steps=steps, dt=a.dt, ranks=ranks, stencil=stencil, kick=a.kick)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case_dir", help="directory to write the case into")
    add_case_arguments(p)
    p.add_argument("--steps", type=int, default=300, help="time steps (default 300)")
    p.add_argument("--stencil", choices=["static", "shipped"], default="static",
                   help="static: stencil built once (default); shipped: rebuilt every step")
    p.add_argument("--ranks", type=int, default=1, help="ranks to decompose for (default 1)")
    p.add_argument("--mesh", action="store_true", help="also mesh (blockMesh, mergeMeshes, ...)")
    p.add_argument("--run", action="store_true", help="also run overPimpleDyMFoam once (implies --mesh)")
    a = p.parse_args(argv)
    c = case_from_args(a, a.ranks, a.steps, a.stencil)
    try:
        root = write_case(a.case_dir, c)
        print(f"wrote {root}: {c.n_cells} cells ({c.n_cells_background} background + "
              f"{c.n_cells_cylinder} O-grid), dt {c.dt:g}, {c.steps} steps, stencil {c.stencil}")
        if a.mesh or a.run:
            env = openfoam_env()
            facts = mesh(root, c, env)
            print(f"meshed with OpenFOAM {version(env)}: {facts}")
        if a.run:
            sys.path.insert(0, str(BENCH))
            import harness
            r = harness.run_command(solver_command(c), name="overPimpleDyMFoam", ranks=c.ranks,
                                    cwd=root, env=env, log=root / "log.overPimpleDyMFoam")
            info = parse_log(r.log)
            print(f"overPimpleDyMFoam: {r.wall_s:.2f} s wall, {info['steps']} steps, "
                  f"{r.wall_s * 1e6 / (c.n_cells * max(c.steps, 1)):.3g} µs/cell-step, "
                  f"p iterations/step {info['fields'].get('p', {}).get('per_step')}")
            if c.forces:
                st = shedding_statistics(*parse_force_coefficients(root), t_start=0.5 * c.end_time)
                print(f"shedding over the second half: {st}")
    except (OpenFOAMError, ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
