#!/usr/bin/python3
"""Generate (and optionally mesh and run) the OpenFOAM v1912 TMR flat plate with k-omega SST.

The case oversea runs from ``cases/verification/flat-plate-sst.yaml`` (NASA
Turbulence Modeling Resource zero-pressure-gradient flat plate, Re = 5e6 per
metre), node for node:

* the mesh is oversea's own: ``oversea mesh <case> --out DIR`` writes the
  grid, this script reads its points from ``DIR/vtk/plate.vtu`` (Python's
  ``vtk`` module), checks that they form the tensor product of one x and one
  y node list (97 x 81 x 2 points for 96 x 80 x 1 cells) and writes an
  OpenFOAM polyMesh (points, faces, owner, neighbour, boundary) straight from
  those lists, every coordinate printed with Python's shortest round-trip
  repr, so OpenFOAM reads back the very same doubles.  No blockMesh: its
  simpleGrading cannot reproduce oversea's x "core" spacing (a uniform core
  with two geometric sides whose ratios are solved separately) except by
  splitting into blocks and trusting round-off, and writing the polyMesh
  removes the question;
* patches: ``inlet`` (x_min), ``outlet`` (x_max), ``top`` (y_max), y_min
  split at the node x = 0 into ``symmetry_ahead`` (symmetryPlane) and
  ``plate`` (wall), ``frontAndBack`` (empty); the split and the face counts
  are checked against oversea's summary.json;
* simpleFoam (steady SIMPLE, as oversea's ``time.mode: steady``), RAS
  kOmegaSST with v1912's default coefficients, nu = 2e-7; free stream
  U = (1 0 0), k = 2.25e-7, omega = 125, also the initial field;
* boundary conditions, chosen to be oversea's own wherever OpenFOAM has the
  same condition:
  inlet: U fixedValue, p zeroGradient, k and omega fixedValue;
  outlet: p fixedValue 0, U, k, omega zeroGradient (oversea's outlet);
  top: oversea's ``far-field`` switches face by face on the flux direction
  between free-stream inflow (U, k, omega fixed, p zeroGradient) and
  outflow (U, k, omega zeroGradient, p fixed 0); OpenFOAM's inletOutlet
  (U, k, omega) and outletInlet (p) are exactly that switch, so they are
  used rather than freestreamVelocity/freestreamPressure (which blend the
  two with a weight, not switch) or slip;
  plate: U noSlip, k fixedValue 0, nut nutLowReWallFunction (nut = 0 on the
  wall), omega omegaWallFunction -- for y+ < 1 (0.4 at x = 0.97 here) it
  sets omega in the wall cell to the viscous 6 nu / (beta1 y^2), y being the
  cell centre's wall distance.  ``--omega-wall fixed`` instead writes
  oversea's resolved-wall condition, Menter's fixedValue
  omega_wall = 60 nu / (beta1 dy^2) on the face (dy = first cell height);
  symmetry_ahead: symmetryPlane; frontAndBack: empty;
* schemes close to oversea's defaults: least-squares gradients (oversea's
  ``gradient: least-squares``), ``bounded Gauss linearUpwind grad(U)`` for
  div(phi,U), ``bounded Gauss upwind`` for k and omega (oversea's
  turbulence convection default), Gauss linear corrected Laplacians, meshWave
  wall distance;
* SIMPLE: relaxation U 0.7, p 0.3 (fields), k and omega 0.7 (equations), as
  oversea's steady defaults and the case file; no residualControl, so a run
  is exactly the asked number of iterations; one pressure solve per
  iteration (simpleFoam has no correctors; oversea makes two);
* solvers: p GAMG (GaussSeidel) to 1e-7 with relTol 0.01, U, k, omega
  smoothSolver (symGaussSeidel) to 1e-8 with relTol 0.1 -- OpenFOAM's usual
  steady choices, not oversea's (GMRES + BoomerAMG for p, BiCGStab + ILU for
  the rest);
* output: nothing during a timing run (writeInterval past the end);
  ``--wall-shear`` adds the wallShearStress function object on the plate,
  executed and written only at write times, and ascii fields at the end, from
  which ``plate_friction`` takes Cf at the station (the face whose centre is
  nearest, as oversea's FlatPlateMetrics does, and linearly interpolated
  between face centres) and the plate's friction drag coefficient.

Debian's package has no RunFunctions/wmake: the utilities are run by hand
(``checkMesh`` to verify the written mesh, then ``simpleFoam``).

Example::

    /usr/bin/python3 bench/flat-plate-sst/openfoam_case.py /tmp/fp --iterations 300 --run
    /usr/bin/python3 bench/flat-plate-sst/openfoam_case.py /tmp/fpc --iterations 3000 --wall-shear --run
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

HERE = Path(__file__).resolve().parent
BENCH = HERE.parent
REPO = BENCH.parent
DEFAULT_CASE = REPO / "cases" / "verification" / "flat-plate-sst.yaml"
DEFAULT_OVERSEA = REPO / "build" / "oversea"

# The environment, utility-running and log-parsing helpers are the cavity
# benchmark's (loaded under another name: every bench has an openfoam_case.py).
sys.path.insert(0, str(BENCH))
import harness  # noqa: E402  (bench/ is not a package)

cavity = harness.load_module(BENCH / "cavity3d" / "openfoam_case.py", "cavity3d_openfoam_case")
OpenFOAMError = cavity.OpenFOAMError
parse_log = cavity.parse_log
version = cavity.version
utility = cavity.utility


TOOLS = ("checkMesh", "simpleFoam")
BETA1 = 0.075  # kOmegaSST beta1, for the Menter wall value of --omega-wall fixed


def openfoam_env() -> dict:
    """The cavity benchmark's environment, checked for this case's tools too."""
    env = cavity.openfoam_env()
    for tool in TOOLS:
        if shutil.which(tool, path=env.get("PATH")) is None:
            raise OpenFOAMError(f"{tool} not found: run apt-get install -y openfoam")
    return env


def _file(root: Path, rel: str, cls: str, body: str) -> None:
    cavity.write_foam_file(root, rel, cls, body, "bench/flat-plate-sst/openfoam_case.py")


# --------------------------------------------------------------------------
# oversea's grid
# --------------------------------------------------------------------------

@dataclass
class PlateGrid:
    """The structured node lists of oversea's flat-plate grid."""

    xs: list[float]
    ys: list[float]
    zs: list[float]
    split: int                      # index of the x node at the leading edge (x = 0)
    patch_faces: dict = field(default_factory=dict)  # oversea's face count per patch
    source: str = ""

    @property
    def nx(self) -> int:
        return len(self.xs) - 1

    @property
    def ny(self) -> int:
        return len(self.ys) - 1

    @property
    def n_cells(self) -> int:
        return self.nx * self.ny

    @property
    def span(self) -> float:
        return self.zs[1] - self.zs[0]

    def describe(self) -> dict:
        return {"cells": [self.nx, self.ny, 1], "n_cells": self.n_cells,
                "x": [self.xs[0], self.xs[-1]], "y": [self.ys[0], self.ys[-1]],
                "z": self.zs, "first_cell_height": self.ys[1] - self.ys[0],
                "leading_edge_node": self.split, "x_leading_edge": self.xs[self.split],
                "symmetry_faces": self.split, "plate_faces": self.nx - self.split,
                "source": self.source}


def _distinct(values: list[float], scale: float) -> list[float]:
    """Sorted distinct values; values closer than 1e-12 * scale must not occur
    (they would mean a non-tensor-product grid), so none are merged."""
    out = sorted(set(values))
    for a, b in zip(out, out[1:]):
        if b - a < 1e-12 * scale:
            raise OpenFOAMError(f"oversea's grid has nodes {a!r} and {b!r} nearly but not exactly equal")
    return out


def read_oversea_grid(oversea: str | os.PathLike = DEFAULT_OVERSEA,
                      case: str | os.PathLike = DEFAULT_CASE,
                      out: Optional[str | os.PathLike] = None) -> PlateGrid:
    """Run ``oversea mesh`` on the case and read its grid's nodes from the VTU.

    Checks that the points are exactly the tensor product of their distinct
    x, y and z values, that the grid is one cell thick, and that oversea's
    symmetry/plate face counts put the split at the node x = 0.
    """
    oversea = Path(oversea)
    if not oversea.is_file():
        raise OpenFOAMError(f"{oversea} not built (cmake --build build)")
    tmp = None
    if out is None:
        tmp = tempfile.mkdtemp(prefix="flat-plate-mesh-")
        out = tmp
    out = Path(out)
    try:
        r = subprocess.run([str(oversea), "mesh", str(case), "--out", str(out)],
                           cwd=REPO, capture_output=True, text=True)
        if r.returncode != 0:
            raise OpenFOAMError(f"oversea mesh failed (exit {r.returncode}):\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
        vtus = sorted((out / "vtk").glob("*.vtu"))
        if len(vtus) != 1:
            raise OpenFOAMError(f"expected one grid VTU in {out / 'vtk'}, found {[v.name for v in vtus]}")
        try:
            import vtk  # Debian's python3-vtk9, there for /usr/bin/python3
        except ImportError as e:
            raise OpenFOAMError(f"Python's vtk module is missing ({e}): run this with /usr/bin/python3 "
                                "(apt-get install python3-vtk9)") from e
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(str(vtus[0]))
        reader.Update()
        ug = reader.GetOutput()
        pts = [ug.GetPoint(i) for i in range(ug.GetNumberOfPoints())]
        summary = json.loads((out / "summary.json").read_text())
    finally:
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    lx = max(p[0] for p in pts) - min(p[0] for p in pts)
    ly = max(p[1] for p in pts) - min(p[1] for p in pts)
    xs = _distinct([p[0] for p in pts], lx)
    ys = _distinct([p[1] for p in pts], ly)
    zs = _distinct([p[2] for p in pts], lx)
    if len(zs) != 2:
        raise OpenFOAMError(f"expected a grid one cell thick in z, found {len(zs)} z levels")
    if len(pts) != len(xs) * len(ys) * 2 or len(set(pts)) != len(pts):
        raise OpenFOAMError(f"oversea's {len(pts)} points are not the tensor product of "
                            f"{len(xs)} x, {len(ys)} y and 2 z values")
    want = {(x, y, z) for x in xs for y in ys for z in zs}
    if want != set(pts):
        raise OpenFOAMError("oversea's points are not a tensor-product grid")
    grid = summary["grids"][0]
    faces = {p["name"]: p["faces"] for p in grid["patches"]}
    if summary.get("cells_total") != (len(xs) - 1) * (len(ys) - 1):
        raise OpenFOAMError(f"oversea reports {summary.get('cells_total')} cells, the nodes make "
                            f"{(len(xs) - 1) * (len(ys) - 1)}")
    split = faces.get("symmetry_ahead")
    if split is None or faces.get("plate") != len(xs) - 1 - split:
        raise OpenFOAMError(f"oversea's y_min patches are not symmetry_ahead + plate: {faces}")
    if abs(xs[split]) > 1e-12 * lx:
        raise OpenFOAMError(f"the symmetry/plate split is at x = {xs[split]!r}, not at 0")
    return PlateGrid(xs=xs, ys=ys, zs=zs, split=split, patch_faces=faces, source=str(vtus[0].name))


# --------------------------------------------------------------------------
# The polyMesh, written from the node lists
# --------------------------------------------------------------------------

PATCHES = ("inlet", "outlet", "top", "symmetry_ahead", "plate", "frontAndBack")


def write_polymesh(root: Path, g: PlateGrid) -> dict:
    """constant/polyMesh from the tensor-product nodes; returns patch -> (nFaces, startFace).

    Point (i, j, k) is i + (nx+1) (j + (ny+1) k), k = 0 the back plane; cell
    (i, j) is i + nx j.  Internal faces come in OpenFOAM's upper-triangular
    order (by owner, then neighbour: the +x face before the +y one, since
    c + 1 < c + nx), each oriented with its right-hand normal from owner to
    neighbour; boundary faces point out of the domain.
    """
    nx, ny = g.nx, g.ny

    def P(i, j, k):
        return i + (nx + 1) * (j + (ny + 1) * k)

    def C(i, j):
        return i + nx * j

    faces, owner, neighbour = [], [], []
    for j in range(ny):
        for i in range(nx):
            if i < nx - 1:  # +x face
                faces.append((P(i + 1, j, 0), P(i + 1, j + 1, 0), P(i + 1, j + 1, 1), P(i + 1, j, 1)))
                owner.append(C(i, j))
                neighbour.append(C(i + 1, j))
            if j < ny - 1:  # +y face
                faces.append((P(i, j + 1, 0), P(i, j + 1, 1), P(i + 1, j + 1, 1), P(i + 1, j + 1, 0)))
                owner.append(C(i, j))
                neighbour.append(C(i, j + 1))
    n_internal = len(faces)
    patches = {}

    def add(name, items):
        patches[name] = (len(items), len(faces))
        for f, c in items:
            faces.append(f)
            owner.append(c)

    add("inlet", [((P(0, j, 0), P(0, j, 1), P(0, j + 1, 1), P(0, j + 1, 0)), C(0, j)) for j in range(ny)])
    add("outlet", [((P(nx, j, 0), P(nx, j + 1, 0), P(nx, j + 1, 1), P(nx, j, 1)), C(nx - 1, j))
                   for j in range(ny)])
    add("top", [((P(i, ny, 0), P(i, ny, 1), P(i + 1, ny, 1), P(i + 1, ny, 0)), C(i, ny - 1))
                for i in range(nx)])

    def bottom(i):
        return (P(i, 0, 0), P(i + 1, 0, 0), P(i + 1, 0, 1), P(i, 0, 1)), C(i, 0)
    add("symmetry_ahead", [bottom(i) for i in range(g.split)])
    add("plate", [bottom(i) for i in range(g.split, nx)])
    back = [((P(i, j, 0), P(i, j + 1, 0), P(i + 1, j + 1, 0), P(i + 1, j, 0)), C(i, j))
            for j in range(ny) for i in range(nx)]
    front = [((P(i, j, 1), P(i + 1, j, 1), P(i + 1, j + 1, 1), P(i, j + 1, 1)), C(i, j))
             for j in range(ny) for i in range(nx)]
    add("frontAndBack", back + front)

    mesh_dir = root / "constant" / "polyMesh"
    shutil.rmtree(mesh_dir, ignore_errors=True)
    points = [(x, y, z) for z in g.zs for y in g.ys for x in g.xs]  # the P(i, j, k) order
    _file(root, "constant/polyMesh/points", "vectorField",
          f"{len(points)}\n(\n" + "\n".join(f"({x!r} {y!r} {z!r})" for x, y, z in points) + "\n)")
    _file(root, "constant/polyMesh/faces", "faceList",
          f"{len(faces)}\n(\n" + "\n".join("4(%d %d %d %d)" % f for f in faces) + "\n)")
    _file(root, "constant/polyMesh/owner", "labelList",
          f"{len(owner)}\n(\n" + "\n".join(map(str, owner)) + "\n)")
    _file(root, "constant/polyMesh/neighbour", "labelList",
          f"{n_internal}\n(\n" + "\n".join(map(str, neighbour)) + "\n)")
    kinds = {"inlet": "patch", "outlet": "patch", "top": "patch", "symmetry_ahead": "symmetryPlane",
             "plate": "wall", "frontAndBack": "empty"}
    entries = []
    for name in PATCHES:
        n, start = patches[name]
        group = f"\n        inGroups        List<word> 1({kinds[name]});" if kinds[name] != "patch" else ""
        entries.append(f"    {name}\n    {{\n        type            {kinds[name]};{group}\n"
                       f"        nFaces          {n};\n        startFace       {start};\n    }}")
    _file(root, "constant/polyMesh/boundary", "polyBoundaryMesh",
          f"{len(PATCHES)}\n(\n" + "\n".join(entries) + "\n)")
    return {name: {"faces": n, "start": s} for name, (n, s) in patches.items()}


# --------------------------------------------------------------------------
# Case files
# --------------------------------------------------------------------------

@dataclass
class PlateCase:
    """Parameters of the OpenFOAM flat-plate case (defaults: the oversea case file)."""

    iterations: int = 300
    nu: float = 2e-7
    speed: float = 1.0
    k: float = 2.25e-7
    omega: float = 125.0
    length: float = 2.0            # plate length (reference area = length x span)
    station: float = 0.97008       # TMR's Cf station
    wall_shear: bool = False       # wallShearStress at the end, ascii fields written
    omega_wall: str = "wallFunction"  # or "fixed": Menter's 60 nu / (beta1 dy^2)
    p_tolerance: float = 1e-7
    p_rel_tol: float = 0.01
    tolerance: float = 1e-8
    rel_tol: float = 0.1
    velocity_relaxation: float = 0.7
    pressure_relaxation: float = 0.3
    turbulence_relaxation: float = 0.7

    def describe(self) -> dict:
        return {"solver": "simpleFoam", "model": "kOmegaSST", "iterations": self.iterations,
                "nu": self.nu, "free_stream": [self.speed, 0, 0], "k": self.k, "omega": self.omega,
                "omega_wall": self.omega_wall, "wall_shear_output": self.wall_shear,
                "p_solver": f"GAMG GaussSeidel tol {self.p_tolerance:g} relTol {self.p_rel_tol:g}",
                "U_k_omega_solver": f"smoothSolver symGaussSeidel tol {self.tolerance:g} "
                                    f"relTol {self.rel_tol:g}",
                "relaxation": {"U": self.velocity_relaxation, "p": self.pressure_relaxation,
                               "k": self.turbulence_relaxation, "omega": self.turbulence_relaxation},
                "schemes": {"grad": "leastSquares", "div(phi,U)": "bounded Gauss linearUpwind grad(U)",
                            "div(phi,k|omega)": "bounded Gauss upwind",
                            "laplacian": "Gauss linear corrected"},
                "boundaries": {"inlet": "U fixedValue, p zeroGradient, k/omega fixedValue",
                               "outlet": "p fixedValue 0, U/k/omega zeroGradient",
                               "top": "U/k/omega inletOutlet (free stream in), p outletInlet 0",
                               "plate": "noSlip, k 0, nutLowReWallFunction, omega "
                                        + ("omegaWallFunction" if self.omega_wall == "wallFunction"
                                           else "fixedValue 60 nu/(beta1 dy^2)"),
                               "symmetry_ahead": "symmetryPlane", "frontAndBack": "empty"}}


def write_case(root: str | os.PathLike, c: PlateCase, g: PlateGrid) -> Path:
    """Write mesh and dictionaries under ``root`` (created; an old mesh and old
    time directories removed)."""
    if c.omega_wall not in ("wallFunction", "fixed"):
        raise ValueError("omega_wall must be wallFunction or fixed")
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    for d in root.iterdir():
        if d.is_dir() and re.fullmatch(r"[0-9.e+-]+", d.name) and d.name != "0":
            shutil.rmtree(d)
    shutil.rmtree(root / "postProcessing", ignore_errors=True)
    write_polymesh(root, g)
    # No output in a timing run: the first write time lies past the end.
    write_interval = c.iterations if c.wall_shear else 10 * c.iterations + 1
    functions = ""
    if c.wall_shear:
        functions = """
functions
{
    wallShearStress
    {
        type            wallShearStress;
        libs            ("libfieldFunctionObjects.so");
        patches         (plate);
        executeControl  writeTime;   // only when fields are written: no cost per iteration
        writeControl    writeTime;
    }
}
"""
    _file(root, "system/controlDict", "dictionary", f"""
application     simpleFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {c.iterations};
deltaT          1;
writeControl    timeStep;
writeInterval   {write_interval};
purgeWrite      0;
writeFormat     ascii;
writePrecision  12;
writeCompression off;
timeFormat      general;
timePrecision   6;
runTimeModifiable false;
{functions}
""")
    _file(root, "system/fvSchemes", "dictionary", """
ddtSchemes      { default steadyState; }
gradSchemes     { default leastSquares; }
divSchemes
{
    default         none;
    div(phi,U)      bounded Gauss linearUpwind grad(U);
    div(phi,k)      bounded Gauss upwind;
    div(phi,omega)  bounded Gauss upwind;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
wallDist        { method meshWave; }
""")
    _file(root, "system/fvSolution", "dictionary", f"""
solvers
{{
    p
    {{
        solver          GAMG;
        smoother        GaussSeidel;
        tolerance       {c.p_tolerance!r};
        relTol          {c.p_rel_tol!r};
    }}
    "(U|k|omega)"
    {{
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       {c.tolerance!r};
        relTol          {c.rel_tol!r};
    }}
}}

SIMPLE
{{
    nNonOrthogonalCorrectors 0;
    consistent      no;
}}

relaxationFactors
{{
    fields      {{ p {c.pressure_relaxation!r}; }}
    equations   {{ U {c.velocity_relaxation!r}; k {c.turbulence_relaxation!r}; omega {c.turbulence_relaxation!r}; }}
}}
""")
    _file(root, "constant/transportProperties", "dictionary", f"""
transportModel  Newtonian;
nu              [0 2 -1 0 0 0 0] {c.nu!r};
""")
    _file(root, "constant/turbulenceProperties", "dictionary", """
simulationType  RAS;
RAS
{
    RASModel        kOmegaSST;
    turbulence      on;
    printCoeffs     on;
}
""")
    write_fields(root, c, g)
    return root


def write_fields(root: Path, c: PlateCase, g: PlateGrid) -> None:
    u = f"({c.speed!r} 0 0)"
    common = """    symmetry_ahead { type symmetryPlane; }
    frontAndBack   { type empty; }"""
    _file(root, "0/U", "volVectorField", f"""
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform {u};
boundaryField
{{
{common}
    inlet   {{ type fixedValue; value uniform {u}; }}
    outlet  {{ type zeroGradient; }}
    top     {{ type inletOutlet; inletValue uniform {u}; value uniform {u}; }}
    plate   {{ type noSlip; }}
}}
""")
    _file(root, "0/p", "volScalarField", f"""
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
{common}
    inlet   {{ type zeroGradient; }}
    outlet  {{ type fixedValue; value uniform 0; }}
    top     {{ type outletInlet; outletValue uniform 0; value uniform 0; }}
    plate   {{ type zeroGradient; }}
}}
""")
    for name, value, dims in (("k", c.k, "[0 2 -2 0 0 0 0]"), ("omega", c.omega, "[0 0 -1 0 0 0 0]")):
        if name == "k":
            wall = "plate   { type fixedValue; value uniform 0; }"
        elif c.omega_wall == "wallFunction":
            wall = f"plate   {{ type omegaWallFunction; value uniform {value!r}; }}"
        else:
            dy = g.ys[1] - g.ys[0]
            wall = f"plate   {{ type fixedValue; value uniform {60 * c.nu / (BETA1 * dy * dy)!r}; }}"
        _file(root, f"0/{name}", "volScalarField", f"""
dimensions      {dims};
internalField   uniform {value!r};
boundaryField
{{
{common}
    inlet   {{ type fixedValue; value uniform {value!r}; }}
    outlet  {{ type zeroGradient; }}
    top     {{ type inletOutlet; inletValue uniform {value!r}; value uniform {value!r}; }}
    {wall}
}}
""")
    _file(root, "0/nut", "volScalarField", f"""
dimensions      [0 2 -1 0 0 0 0];
internalField   uniform 0;
boundaryField
{{
{common}
    inlet   {{ type calculated; value uniform 0; }}
    outlet  {{ type calculated; value uniform 0; }}
    top     {{ type calculated; value uniform 0; }}
    plate   {{ type nutLowReWallFunction; value uniform 0; }}
}}
""")


# --------------------------------------------------------------------------
# Checking the mesh, running, reading the wall shear
# --------------------------------------------------------------------------

def check_mesh(root: str | os.PathLike, g: PlateGrid, env: dict) -> dict:
    """checkMesh must pass (but for the aspect ratio) and find oversea's cell count and volume;
    the points file is read back and compared with the node lists."""
    root = Path(root)
    utility(root, env, "checkMesh")
    text = (root / "log.checkMesh").read_text(errors="replace")
    # The wall layers are 3.9e-6 m thin and 5 mm to 0.12 m long: checkMesh's
    # aspect-ratio check fails by design (oversea reports the same 30 799);
    # any other failed check means a broken mesh.
    failures = [l.strip() for l in text.splitlines() if l.strip().startswith("***")]
    others = [l for l in failures if not l.startswith("***High aspect ratio cells")]
    if others or ("Mesh OK." not in text and len(failures) != 1):
        tail = "\n".join(text.splitlines()[-25:])
        raise OpenFOAMError(f"checkMesh did not pass ({root}/log.checkMesh):\n{tail}")
    cells = re.search(r"^\s*cells:\s+(\d+)", text, re.M)
    volume = re.search(r"Total volume = (\S+)\.", text)
    expected_volume = (g.xs[-1] - g.xs[0]) * (g.ys[-1] - g.ys[0]) * g.span
    facts = {"checkMesh": "Mesh OK." if not failures else "OK but " + "; ".join(failures),
             "cells": int(cells.group(1)) if cells else None,
             "total_volume": float(volume.group(1)) if volume else None,
             "expected_volume": expected_volume}
    if facts["cells"] != g.n_cells or facts["total_volume"] is None or \
            abs(facts["total_volume"] - expected_volume) > 1e-6 * expected_volume:
        raise OpenFOAMError(f"checkMesh's mesh is not oversea's: {facts}")
    pts = read_points(root / "constant" / "polyMesh" / "points")
    want = [(x, y, z) for z in g.zs for y in g.ys for x in g.xs]
    facts["points_identical"] = pts == want
    if not facts["points_identical"]:
        raise OpenFOAMError("the points file does not read back as oversea's nodes")
    return facts


_VECTOR = re.compile(r"\(\s*([^\s()]+)\s+([^\s()]+)\s+([^\s()]+)\s*\)")


def read_points(path: Path) -> list[tuple[float, float, float]]:
    text = path.read_text()
    body = text[text.index("// * *"):]
    m = re.search(r"\n(\d+)\s*\n\(", body)
    n = int(m.group(1))
    out = [(float(a), float(b), float(c)) for a, b, c in _VECTOR.findall(body, m.end())[:n]]
    if len(out) != n:
        raise OpenFOAMError(f"{path}: expected {n} points, read {len(out)}")
    return out


INITIAL_RE = re.compile(r"Solving for (\w+), Initial residual = ([^,\s]+),")


def last_initial_residuals(path: str | os.PathLike) -> dict:
    """Each field's initial residual at its last solve: how far from converged
    the run stopped (the final residuals only say the linear solver met relTol)."""
    out = {}
    for m in INITIAL_RE.finditer(Path(path).read_text(errors="replace")):
        out[m.group(1)] = float(m.group(2))
    return out


def solver_command() -> list[str]:
    return ["simpleFoam"]


def latest_time(root: Path) -> Optional[Path]:
    times = []
    for d in root.iterdir():
        if d.is_dir() and d.name != "0":
            try:
                times.append((float(d.name), d))
            except ValueError:
                pass
    return max(times)[1] if times else None


def plate_friction(root: str | os.PathLike, c: PlateCase, g: PlateGrid) -> dict:
    """Cf at the station and the plate's friction C_D from the wallShearStress
    field of the latest time directory.

    v1912's wallShearStress is -(n . R_eff) on the wall's outward normal n,
    the stress the wall exerts on the fluid (kinematic: divided by rho):
    its x component is negative under an attached layer, so the skin friction
    on the plate (signed along +x, as oversea reports it) is tau = -value_x and
    Cf = 2 tau / U^2.  Faces are in the order write_polymesh gave the plate,
    x increasing.
    """
    root = Path(root)
    t = latest_time(root)
    if t is None or not (t / "wallShearStress").exists():
        raise OpenFOAMError(f"no wallShearStress field under {root}")
    text = (t / "wallShearStress").read_text()
    m = re.search(r"\bplate\b\s*\{[^}]*?value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", text, re.S)
    if not m:
        raise OpenFOAMError(f"{t / 'wallShearStress'}: no nonuniform value on the plate")
    n = int(m.group(1))
    vals = [(float(a), float(b), float(c3)) for a, b, c3 in _VECTOR.findall(text, m.end())[:n]]
    xs = g.xs[g.split:]
    if n != len(xs) - 1 or len(vals) != n:
        raise OpenFOAMError(f"{t / 'wallShearStress'}: {len(vals)} plate values, expected {len(xs) - 1}")
    centres = [0.5 * (a + b) for a, b in zip(xs, xs[1:])]
    tau = [-v[0] for v in vals]
    cf = [2 * s / c.speed ** 2 for s in tau]
    nearest = min(range(n), key=lambda k: abs(centres[k] - c.station))
    k = max(0, min(n - 2, next((i for i in range(n - 1) if centres[i + 1] >= c.station), n - 2)))
    w = (c.station - centres[k]) / (centres[k + 1] - centres[k])
    cf_interp = (1 - w) * cf[k] + w * cf[k + 1]
    force = sum(s * (b - a) * g.span for s, a, b in zip(tau, xs, xs[1:]))
    cd = force / (0.5 * c.speed ** 2 * c.length * g.span)
    y_centre = 0.5 * (g.ys[1] - g.ys[0])
    return {"time": t.name, "station": c.station, "nearest_face_centre": centres[nearest],
            "cf_nearest_face": cf[nearest], "cf_interpolated": cf_interp, "cd_plate": cd,
            "y_plus_at_station": y_centre * math.sqrt(abs(tau[nearest])) / c.nu}


# --------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------

def add_case_arguments(p: argparse.ArgumentParser) -> None:
    """The case options shared with run.py."""
    p.add_argument("--oversea", default=str(DEFAULT_OVERSEA), help="oversea binary (default build/oversea)")
    p.add_argument("--oversea-case", default=str(DEFAULT_CASE),
                   help="the case whose grid is copied (default cases/verification/flat-plate-sst.yaml)")
    p.add_argument("--omega-wall", choices=["wallFunction", "fixed"], default="wallFunction",
                   help="omega on the plate: omegaWallFunction (default) or oversea's fixedValue "
                        "60 nu/(beta1 dy^2)")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("case_dir", help="directory to write the case into")
    add_case_arguments(p)
    p.add_argument("--iterations", type=int, default=300, help="SIMPLE iterations (default 300)")
    p.add_argument("--wall-shear", action="store_true",
                   help="write the fields and wallShearStress at the end, and report Cf and C_D")
    p.add_argument("--mesh", action="store_true", help="also check the mesh (checkMesh)")
    p.add_argument("--run", action="store_true", help="also run simpleFoam once (implies --mesh)")
    a = p.parse_args(argv)
    try:
        g = read_oversea_grid(a.oversea, a.oversea_case)
        c = PlateCase(iterations=a.iterations, wall_shear=a.wall_shear, omega_wall=a.omega_wall)
        root = write_case(a.case_dir, c, g)
        print(f"wrote {root}: {g.nx} x {g.ny} = {g.n_cells} cells from oversea's grid "
              f"({g.split} symmetry + {g.nx - g.split} plate faces), {c.iterations} iterations")
        if a.mesh or a.run:
            env = openfoam_env()
            print(f"checked with OpenFOAM {version(env)}: {check_mesh(root, g, env)}")
        if a.run:
            sys.path.insert(0, str(BENCH))
            import harness
            r = harness.run_command(solver_command(), name="simpleFoam", cwd=root, env=env,
                                    log=root / "log.simpleFoam")
            info = parse_log(r.log)
            print(f"simpleFoam: {r.wall_s:.2f} s wall, {info['steps']} iterations, "
                  f"{r.wall_s * 1e6 / (g.n_cells * max(c.iterations, 1)):.3g} µs/cell/iteration, "
                  f"CPU {info.get('last_exec_s')} s")
            if c.wall_shear:
                print(f"plate friction: {plate_friction(root, c, g)}")
    except (OpenFOAMError, ValueError, RuntimeError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
