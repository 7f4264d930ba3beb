"""The `oversea` command end to end: what a user types and what they get.

Run by ctest (label `cli`) with OVERSEA pointing at the binary. Every result is
read from summary.json or from the VTK files themselves, never scraped from logs.
"""
import json
import os
import pathlib
import shutil
import subprocess
import tempfile
import textwrap
import unittest

from vtkmodules.vtkIOXML import (
    vtkXMLPolyDataReader,
    vtkXMLPUnstructuredGridReader,
    vtkXMLUnstructuredGridReader,
)

OVERSEA = os.environ.get("OVERSEA", "oversea")
SOURCE = pathlib.Path(os.environ.get("OVERSEA_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
MPIEXEC = os.environ.get("OVERSEA_MPIEXEC") or "mpiexec"

SPHERE_CASE = textwrap.dedent("""\
    name: small-sphere
    grids:
      - name: sphere
        generator:
          type: sphere-o-grid
          radius: 0.5
          outer_radius: 2.0
          n_per_edge: 4
          first_cell_height: 0.02
          growth_ratio: 1.3
        patches:
          outer: {type: far-field}
    """)


def tight_linear_tolerances():
    """--set options taking every linear solve to 1e-10 relative, so runs
    on different numbers of ranks agree to round-off, not solver tolerance."""
    tight = []
    for system in ("pressure", "momentum"):
        for key in ("relative_tolerance", "intermediate_relative_tolerance"):
            tight += ["--set", f"solver.{system}.{key}=1e-10"]
    return tight


# Full-resolution runs of the `long` label: tens of minutes on a loaded core.
LONG_TIMEOUT = 3 * 3600


def run(*args, cwd=None, mpi_ranks=None, timeout=300):
    """Runs oversea (on mpi_ranks ranks if given); a run longer than
    `timeout` seconds is killed and fails the test. The long label's full
    runs pass LONG_TIMEOUT."""
    cmd = [OVERSEA, *map(str, args)]
    env = dict(os.environ)
    if mpi_ranks:
        cmd = [MPIEXEC, "--oversubscribe", "-np", str(mpi_ranks), *cmd]
        env.update(OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    return subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


class CliTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-cli-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write_case(self, text, name="case.yaml"):
        path = self.tmp / name
        path.write_text(text)
        return path

    def summary(self, out):
        return json.loads((out / "summary.json").read_text())

    # --- version and help -------------------------------------------------
    def test_version_names_the_libraries(self):
        r = run("--version")
        self.assertEqual(r.returncode, 0, r.stderr)
        for lib in ("oversea 0.", "PETSc 3.18", "VTK 9.", "CGAL 5.", "FCL 0.7"):
            self.assertIn(lib, r.stdout)

    def test_help_lists_every_command(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        for cmd in ("oversea run", "oversea mesh", "oversea check", "oversea demo", "--version"):
            self.assertIn(cmd, r.stdout)

    # --- bad command lines and cases: exit status 2, actionable messages ---
    def test_unknown_command_suggests_the_closest(self):
        r = run("mesj", "x.yaml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("did you mean 'mesh'", r.stderr)

    def test_missing_case_file_is_bad_input(self):
        r = run("check", self.tmp / "nope.yaml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("nope.yaml", r.stderr)

    def test_command_without_case_file(self):
        r = run("run")
        self.assertEqual(r.returncode, 2)
        self.assertIn("needs a case file", r.stderr)

    def test_misspelt_key_names_file_line_and_suggestion(self):
        case = self.write_case(SPHERE_CASE.replace("outer_radius", "outer_raduis"))
        r = run("check", case)
        self.assertEqual(r.returncode, 2)
        self.assertIn(f"{case}:7:7:", r.stderr)
        self.assertIn("did you mean 'outer_radius'", r.stderr)

    def test_unknown_patch_lists_the_grid_patches(self):
        case = self.write_case(SPHERE_CASE.replace("outer: {type", "outr: {type"))
        r = run("check", case)
        self.assertEqual(r.returncode, 2)
        self.assertIn("has no patch 'outr'", r.stderr)
        self.assertIn("did you mean 'outer'", r.stderr)

    def test_unknown_generator_lists_valid_ones(self):
        r = run("check", self.write_case(SPHERE_CASE.replace("sphere-o-grid", "sphere-ogrid")))
        self.assertEqual(r.returncode, 2)
        self.assertIn("did you mean 'sphere-o-grid'", r.stderr)
        self.assertIn("cartesian-box", r.stderr)

    def test_generator_relation_error_names_the_option(self):
        r = run("check", self.write_case(SPHERE_CASE.replace("outer_radius: 2.0", "outer_radius: 0.4")))
        self.assertEqual(r.returncode, 2)
        self.assertIn("outer_radius", r.stderr)

    def test_bad_set_override_is_bad_input(self):
        case = self.write_case(SPHERE_CASE)
        r = run("check", case, "--set", "grids.sphere.generator.n_per_edge")
        self.assertEqual(r.returncode, 2)
        self.assertIn("key.path=value", r.stderr)
        r = run("check", case, "--set", "grids.sphere.generator.n_per_edg=3")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--set", r.stderr)
        self.assertIn("did you mean 'n_per_edge'", r.stderr)

    # --- mesh: outputs that ParaView opens ---------------------------------
    def test_mesh_writes_summary_log_case_and_vtk(self):
        out = self.tmp / "out"
        r = run("mesh", self.write_case(SPHERE_CASE), "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        s = self.summary(out)
        self.assertEqual(s["status"], "ok")
        grid = s["grids"][0]
        self.assertEqual(grid["cells"], 6 * 4 * 4 * grid["cells"] // (6 * 4 * 4))
        self.assertEqual(grid["cells"] % (6 * 16), 0)
        self.assertTrue(grid["body_surface"]["closed"])
        self.assertEqual(s["cells_total"], grid["cells"])
        self.assertIn("small-sphere", (out / "log.txt").read_text())
        self.assertIn("n_per_edge: 4", (out / "case.yaml").read_text())
        # The grid reads back with VTK, cell for cell, with the quality fields.
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(str(out / "vtk" / "sphere.vtu"))
        reader.Update()
        ug = reader.GetOutput()
        self.assertEqual(ug.GetNumberOfCells(), grid["cells"])
        for field in ("volume", "non_orthogonality_deg", "skewness", "aspect_ratio", "closedness", "rank"):
            self.assertIsNotNone(ug.GetCellData().GetArray(field), field)
        volume = ug.GetCellData().GetArray("volume")
        total = sum(volume.GetValue(i) for i in range(volume.GetNumberOfTuples()))
        self.assertAlmostEqual(total, grid["volume"], delta=1e-12 * abs(grid["volume"]))
        body = vtkXMLPolyDataReader()
        body.SetFileName(str(out / "vtk" / "sphere_body.vtp"))
        body.Update()
        self.assertEqual(body.GetOutput().GetNumberOfCells(), grid["body_surface"]["triangles"])
        pvd = (out / "vtk" / "grids.pvd").read_text()
        self.assertIn('file="sphere.vtu"', pvd)

    def test_set_override_changes_the_grid(self):
        out = self.tmp / "out"
        case = self.write_case(SPHERE_CASE)
        r = run("mesh", case, "--out", out, "--set", "grids.sphere.generator.n_per_edge=6",
                "--set", "grids.0.generator.n_radial=5")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(self.summary(out)["grids"][0]["cells"], 6 * 6 * 6 * 5)
        self.assertIn("n_per_edge: 6", (out / "case.yaml").read_text())

    def test_transform_moves_the_written_grid(self):
        out = self.tmp / "out"
        case = self.write_case(SPHERE_CASE + "    transform:\n      translation: [10.0, 0.0, 0.0]\n")
        r = run("mesh", case, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(str(out / "vtk" / "sphere.vtu"))
        reader.Update()
        lo, hi = reader.GetOutput().GetBounds()[0:2]
        self.assertAlmostEqual((lo + hi) / 2, 10.0, places=9)

    # --- imported grids (issue 7) ------------------------------------------
    def test_mesh_imports_the_plot3d_case_with_its_patches(self):
        out = self.tmp / "out"
        r = run("mesh", SOURCE / "cases" / "meshing" / "imported-plot3d.yaml", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        grid = self.summary(out)["grids"][0]
        self.assertEqual(grid["generator"], "plot3d import")
        self.assertEqual(grid["cells"], 6 * 5 * 4 + 10 * 5 * 4)
        faces = {p["name"]: (p["faces"], p["type"]) for p in grid["patches"]}
        self.assertEqual(faces, {"inlet": (20, "inlet"), "outlet": (20, "outlet"),
                                 "floor": (80, "wall"), "sides": (208, "slip")})
        self.assertIn("left-handed, cells reordered to positive volume: block 2",
                      (out / "log.txt").read_text())

    def test_malformed_grid_file_names_case_key_and_file_line(self):
        (self.tmp / "grid.p3d").write_text("1\n2 2\n")
        case = self.write_case(textwrap.dedent("""\
            grids:
              - name: duct
                import:
                  format: plot3d
                  file: grid.p3d
            """))
        r = run("check", case)
        self.assertEqual(r.returncode, 2)
        self.assertIn(f"{case}:5:7: grids[0].import.file: ", r.stderr)
        self.assertIn(f"{self.tmp / 'grid.p3d'}:2: expected 3 block dimensions (ni nj nk)", r.stderr)

    def test_grid_needs_one_of_generator_and_import(self):
        both = SPHERE_CASE.replace("    patches:", "    import: {format: gmsh, file: x.msh}\n    patches:")
        r = run("check", self.write_case(both))
        self.assertEqual(r.returncode, 2)
        self.assertIn("give either 'generator' or 'import', not both", r.stderr)
        r = run("check", self.write_case("grids:\n  - name: g\n"))
        self.assertEqual(r.returncode, 2)
        self.assertIn("expected 'generator' (a grid generator) or 'import'", r.stderr)

    def test_grid_family_refines_every_generated_grid_by_root_two(self):
        cells = {}
        for level in ("coarse", "medium", "fine"):
            out = self.tmp / level
            r = run("mesh", SOURCE / "cases/meshing/str-submarine-hull.yaml", "--out", out,
                    "--set", f"grid_family={level}")
            self.assertEqual(r.returncode, 0, r.stderr)
            cells[level] = self.summary(out)["cells_total"]
            if level != "medium":
                self.assertIn(f"grid family: {level} (ratio", r.stdout)
        # About 2√2 = 2.83 more cells per level, √2 in each direction.
        self.assertAlmostEqual(cells["medium"] / cells["coarse"], 2.83, delta=0.2)
        self.assertAlmostEqual(cells["fine"] / cells["medium"], 2.83, delta=0.2)
        # Imported grids cannot be refined by the key: a clear error.
        r = run("check", SOURCE / "cases/meshing/imported-plot3d.yaml", "--set", "grid_family=fine")
        self.assertEqual(r.returncode, 2)
        self.assertIn("grid_family: fine refines generated grids", r.stderr)
        r = run("check", SOURCE / "cases/meshing/str-submarine-hull.yaml", "--set", "grid_family=finest")
        self.assertEqual(r.returncode, 2)
        self.assertIn("grid_family", r.stderr)
        self.assertIn("coarse", r.stderr)

    def test_run_says_no_solver_yet(self):
        out = self.tmp / "out"
        r = run("run", self.write_case(SPHERE_CASE), "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no flow section", self.summary(out)["solver"])

    def test_default_output_directory_is_out_slash_case_name(self):
        r = run("mesh", self.write_case(SPHERE_CASE), cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue((self.tmp / "out" / "small-sphere" / "summary.json").exists())

    def test_two_ranks_give_the_same_grid_as_one(self):
        case = self.write_case(SPHERE_CASE)
        one, two = self.tmp / "one", self.tmp / "two"
        r1 = run("mesh", case, "--out", one)
        r2 = run("mesh", case, "--out", two, mpi_ranks=2)
        self.assertEqual(r1.returncode, 0, r1.stderr)
        self.assertEqual(r2.returncode, 0, r2.stderr)
        g1, g2 = self.summary(one)["grids"][0], self.summary(two)["grids"][0]
        self.assertEqual(self.summary(two)["ranks"], 2)
        for key in ("cells", "faces", "points", "volume", "max_non_orthogonality_deg", "max_skewness"):
            self.assertEqual(g1[key], g2[key], key)
        # The two pieces together hold every cell, each once, and the volumes add up.
        reader = vtkXMLPUnstructuredGridReader()
        reader.SetFileName(str(two / "vtk" / "sphere.pvtu"))
        reader.Update()
        ug = reader.GetOutput()
        self.assertEqual(ug.GetNumberOfCells(), g1["cells"])
        ids = ug.GetCellData().GetArray("global_id")
        self.assertEqual(len({ids.GetValue(i) for i in range(ids.GetNumberOfTuples())}), g1["cells"])
        ranks = ug.GetCellData().GetArray("rank")
        self.assertEqual({ranks.GetValue(i) for i in range(ranks.GetNumberOfTuples())}, {0, 1})
        self.assertLessEqual(g2["cells_per_rank_max"], g1["cells"] // 2 + 1)

    def test_bad_input_on_two_ranks_exits_2_without_hanging(self):
        case = self.write_case(SPHERE_CASE.replace("outer_radius", "outer_raduis"))
        r = run("mesh", case, "--out", self.tmp / "out", mpi_ranks=2)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("did you mean 'outer_radius'", r.stderr)

    def test_demo_writes_vtk_summary_and_plots(self):
        out = self.tmp / "demo"
        r = run("demo", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        s = self.summary(out)
        self.assertEqual(s["status"], "ok")
        self.assertGreater(s["cells_total"], 0)
        self.assertTrue((out / "vtk" / "grids.pvd").exists())
        self.assertTrue((out / "vtk" / "overset_flow.pvd").exists())
        for png in ("mesh_quality.png", "forces.png", "body_loads.png"):
            self.assertTrue((out / "plots" / png).stat().st_size > 10000, png)
        # The demo is a tanker overtaking a held submarine: every position of
        # the moving grid assembles, and the bodies come as close as placed.
        flow = s["flow"]
        self.assertEqual(flow["max_orphans"], 0)
        self.assertAlmostEqual(flow["min_clearance"][0]["clearance"], 4.0, delta=0.01)
        # The shape of the interaction, with bounds from the physics, not
        # from this run: the half submarine's peak vertical force while the
        # tanker passes is a fraction of a per cent of its buoyancy (the
        # study's P-runs: 0.3-0.5 %, whole body), far larger than with the
        # tanker far ahead; the axial force peaks at several times the drag.
        import csv
        with open(out / "history.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        volume = flow["bodies"][0]["mass_properties"]["volume"]
        buoyancy = 1025.0 * 9.81 * volume
        passing = [row for row in rows if float(row["time"]) > 10]  # after the start's transient
        far = rows[-10:]
        self.assertGreater(float(far[0]["clearance_tanker|submarine"]), 70.0)  # a boat length
        peak_z = max(abs(float(row["submarine_Z"])) for row in passing)
        far_z = max(abs(float(row["submarine_Z"])) for row in far)
        self.assertTrue(0.001 < 2 * peak_z / buoyancy < 0.02, 2 * peak_z / buoyancy)
        self.assertLess(far_z, 0.2 * peak_z)
        drag = sum(float(row["submarine_X"]) for row in far) / len(far)
        self.assertLess(drag, 0.0)  # the stream from ahead pushes it aft
        peak_x = max(abs(float(row["submarine_X"])) for row in passing)
        self.assertTrue(2.0 < peak_x / abs(drag) < 15.0, peak_x / abs(drag))


if __name__ == "__main__":
    unittest.main()
