"""Overset grids through the command: assembly statistics in the log and
summary.json, iblank in the VTK files, free-stream preservation across the
receptor rows, and clear errors for orphans and for what is not there yet."""
import json
import pathlib
import re
import shutil
import tempfile
import unittest

from test_cli import SOURCE, run, tight_linear_tolerances


def cell_array(vtu, name):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(str(vtu))
    r.Update()
    a = r.GetOutput().GetCellData().GetArray(name)
    return None if a is None else vtk_to_numpy(a)


class OversetTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-overset-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_mesh_reports_assembly_and_writes_iblank(self):
        out = self.tmp / "mesh"
        r = run("mesh", SOURCE / "cases/meshing/cylinder-overset.yaml", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("assembly: grid 'background'", r.stdout)
        a = json.loads((out / "summary.json").read_text())["assembly"]
        self.assertEqual(a["orphans"], 0)
        background, cylinder = a["grids"]
        self.assertGreater(background["body_hole"], 0)      # cells inside the cylinder
        self.assertGreater(background["hole"], background["body_hole"])  # and cut by the finer grid
        self.assertGreater(background["receptor"], 0)
        self.assertEqual(cylinder["hole"], 0)
        self.assertGreater(cylinder["receptor"], 0)         # its outer ring
        for g in a["grids"]:
            self.assertEqual(g["field"] + g["receptor"] + g["hole"] + g["orphan"],
                             {"background": 9600, "cylinder": 3552}[g["name"]])
        iblank = cell_array(out / "vtk/background.vtu", "iblank")
        self.assertIsNotNone(iblank)
        self.assertEqual(sorted(set(iblank.tolist())), [-1.0, 0.0, 1.0])
        self.assertEqual(int((iblank == 0).sum()), background["hole"])

    def test_uniform_stream_is_preserved_to_round_off(self):
        out = self.tmp / "uniform"
        r = run("run", SOURCE / "cases/verification/uniform-flow-overset.yaml", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertLess(flow["max_velocity_deviation"], 1e-12)
        iblank = cell_array(out / "vtk/overset_20.vtu", "iblank")
        self.assertIn(-1.0, iblank.tolist())

    def test_uniform_stream_through_refinement_levels_on_1_and_2_ranks(self):
        # 2:1 faces between levels, polyhedra beside them, a symmetry plane.
        for ranks in (1, 2):
            out = self.tmp / f"refined{ranks}"
            r = run("run", SOURCE / "cases/verification/uniform-flow-refined.yaml", "--out", out,
                    mpi_ranks=ranks if ranks > 1 else None)
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((out / "summary.json").read_text())["flow"]
            self.assertLess(flow["max_velocity_deviation"], 1e-12)

    def test_tanker_and_submarine_configurations_assemble_without_orphans(self):
        # Issue 7: the study's C1 (half domain, sail tip 4 m under the keel)
        # and C5 (crossing, 9 m) configurations, every grid generated.
        for case, clearance in (("overtaking-static", 4.0), ("crossing-static", 9.0)):
            out = self.tmp / case
            r = run("mesh", SOURCE / f"cases/interaction/{case}.yaml", "--out", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(summary["orphans_total"], 0, case)
            self.assertAlmostEqual(summary["clearance_m"], clearance, delta=0.01, msg=case)
            self.assertGreater(summary["cells_total"], 100000)
            self.assertGreater(summary["assembly_time_s"], 0.0)
            names = [g["name"] for g in summary["assembly"]["grids"]]
            self.assertIn("sail", names)
            self.assertIn("tanker", names)
            # Holes cut in the background by both bodies, for ParaView to hide.
            iblank = cell_array(out / "vtk/background.vtu", "iblank")
            self.assertIn(0.0, iblank.tolist())
            self.assertIn("clearance tanker to submarine:", r.stdout + r.stderr)
            # The tanker's centre of buoyancy, 143.8 m aft of its bow and
            # 8.59 m deep (its form's), where the case places it.
            tanker = next(g for g in summary["grids"] if g["name"] == "tanker")
            cb = tanker["body_surface"]["centre_of_volume"]
            if case == "overtaking-static":
                self.assertAlmostEqual(cb[0], 150.0 - 143.81, delta=0.05)
            self.assertAlmostEqual(cb[2], 8.59, delta=0.02)

    def test_appended_submarines_assemble_without_orphans_on_1_and_2_ranks(self):
        # Issue 7: hull, sail and three fins with no tanker overhead. At the
        # junctions each grid's receptors fall in the other's receptors or in
        # its cells straddling the wall; they take the field cells around
        # those, never a receptor (no receptor rows chain), and none is left
        # an orphan. (With receptor donors this case had 81 orphans and its
        # momentum ILU failed on the chains' singular blocks; the flow steps
        # run as the case's ctest.)
        grids = []
        for ranks in (None, 2):
            out = self.tmp / f"sub{ranks}"
            r = run("mesh", SOURCE / "cases/interaction/submarine-appended.yaml", "--out", out,
                    mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(summary["orphans_total"], 0)
            grids.append(summary["assembly"]["grids"])
        self.assertEqual(grids[0], [dict(g, seconds=grids[0][k]["seconds"])
                                    for k, g in enumerate(grids[1])])
        by_name = {g["name"]: g for g in grids[0]}
        for name in ("hull", "sail", "fin-upper", "fin-lower", "fin-port"):
            self.assertGreater(by_name[name]["indirect_donor"], 0, name)
            self.assertGreater(by_name[name]["receptor"], by_name[name]["indirect_donor"], name)
        # SUBOFF AFF-8 at model scale: thin fins rooted in the tail cone.
        out = self.tmp / "suboff"
        r = run("mesh", SOURCE / "cases/meshing/suboff-appended.yaml", "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        summary = json.loads((out / "summary.json").read_text())
        self.assertEqual(summary["orphans_total"], 0)

    def test_a_cell_in_the_sliver_of_a_warped_wall_takes_that_wall_cell(self):
        # The demo's tanker with its bow 16 m ahead of the submarine's
        # midlength: one background cell's centre lies 0.6 mm outside the
        # tanker grid's first wall cell, in the sliver between its warped
        # wall faces and the hull's triangulation (so neither a hole nor in
        # any cell). It was an orphan; it now takes that wall cell.
        out = self.tmp / "sliver"
        r = run("mesh", SOURCE / "cases/demo.yaml", "--out", out, "--set", "output.vtk=false",
                "--set", "grids.tanker.transform.translation=[16.0,0.0,0.0]")
        self.assertEqual(r.returncode, 0, r.stderr)
        summary = json.loads((out / "summary.json").read_text())
        self.assertEqual(summary["orphans_total"], 0)
        by_name = {g["name"]: g for g in summary["assembly"]["grids"]}
        self.assertEqual(by_name["background"]["near_donor"], 1)
        self.assertEqual(by_name["tanker"]["near_donor"], 0)

    def test_coarse_overset_cylinder_sheds(self):
        # Shedding starts and settles on an O-grid over a coarse background
        # (its grids put St within a few per cent of 0.164; the accuracy
        # checks are in test_flow_long).
        out = self.tmp / "shedding"
        r = run("run", SOURCE / "cases/verification/cylinder-re100-overset-coarse.yaml", "--out", out,
                "--set", "output.vtk=false")
        self.assertEqual(r.returncode, 0, r.stderr)
        s = json.loads((out / "summary.json").read_text())
        self.assertEqual(s["assembly"]["orphans"], 0)
        self.assertGreaterEqual(s["flow"]["shedding_periods"], 5)
        self.assertTrue(0.14 < s["flow"]["strouhal"] < 0.19, s["flow"]["strouhal"])

    def test_body_key_needs_a_grid_that_wraps_a_body(self):
        r = run("check", SOURCE / "cases/interaction/overtaking-static.yaml",
                "--set", "grids.background.body=submarine")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--set grids.background.body=submarine", r.stderr)  # where it came from
        self.assertIn("grids[0].body", r.stderr)
        self.assertIn("wraps no body", r.stderr)

    def test_orphans_above_the_limit_stop_with_the_grid_and_count(self):
        # The O-grid pushed past the background's edge: its outer cells there
        # have no donor.
        r = run("mesh", SOURCE / "cases/meshing/cylinder-overset.yaml", "--out", self.tmp / "o",
                "--set", "grids.cylinder.transform.translation=[15.0,0.0,0.0]")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("grid 'cylinder'", r.stderr)
        self.assertIn("orphans", r.stderr)
        # All of them are written before the stop, at their cell centres.
        orphans = self.tmp / "o" / "vtk" / "orphans.vtp"
        self.assertIn(str(orphans), r.stderr)
        count = int(re.search(r"(\d+) orphan cells", r.stderr).group(1))
        import vtk
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(str(orphans))
        reader.Update()
        data = reader.GetOutput()
        self.assertEqual(data.GetNumberOfPoints(), count)
        self.assertEqual(data.GetNumberOfVerts(), count)
        grids = data.GetPointData().GetArray("grid")
        self.assertEqual({int(grids.GetValue(k)) for k in range(count)}, {1})  # the O-grid
        # The O-grid was moved to x = 15, the background's edge: they lie past it.
        self.assertTrue(all(data.GetPoint(k)[0] > 15.0 for k in range(count)))

    def test_two_ranks_give_the_one_rank_answer(self):
        # The composite mesh is partitioned by position, so a receptor and its
        # donors (same place, other grid) land on the same rank or in its
        # ghost layer; the receptor rows then couple across ranks like faces.
        # 20 SIMPLE iterations are far from converged, where each pressure
        # solve's tolerance still shows: they are taken to 1e-6 here (steady
        # runs stop them at 0.01 by default), so the two agree to that.
        forces = []
        for ranks in (None, 2):
            out = self.tmp / f"r{ranks}"
            r = run("run", SOURCE / "cases/verification/cylinder-re40-overset.yaml", "--out", out,
                    "--set", "time.steps=20",
                    "--set", "solver.pressure.intermediate_relative_tolerance=1e-6",
                    mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = (out / "history.csv").read_text().splitlines()
            header = rows[0].split(",")
            last = dict(zip(header, map(float, rows[-1].split(","))))
            forces.append((last["force_pressure_x_cylinder/wall"], last["force_viscous_x_cylinder/wall"]))
        for a, b in zip(*forces):
            self.assertAlmostEqual(a, b, delta=1e-5 * abs(a))

    def test_donors_beyond_the_ghost_layer_give_the_one_rank_answer(self):
        # On this three-grid case some receptors' donors lie on the other rank
        # beyond its face layer of ghosts; they arrive as extra ghosts (donor
        # halos). With tight linear tolerances 1 and 2 ranks must agree to
        # round-off, not just to the default solver tolerance.
        tight = tight_linear_tolerances()
        forces = []
        for ranks in (None, 2):
            out = self.tmp / f"h{ranks}"
            r = run("run", SOURCE / "cases/verification/cylinder-re100-overset.yaml", "--out", out,
                    "--set", "time.steps=5", *tight, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = (out / "history.csv").read_text().splitlines()
            header = rows[0].split(",")
            last = dict(zip(header, map(float, rows[-1].split(","))))
            flow = json.loads((out / "summary.json").read_text())["flow"]
            forces.append(([last[f"force_{part}_{axis}_cylinder/wall"]
                            for part in ("pressure", "viscous") for axis in "xy"],
                           [flow[f"final_residual_{k}"] for k in "uvp"]))
        # history.csv has six significant digits; summary.json all of them.
        for a, b in zip(forces[0][0], forces[1][0]):
            self.assertAlmostEqual(a, b, delta=2e-6 * abs(a))
        for a, b in zip(forces[0][1], forces[1][1]):
            self.assertAlmostEqual(a, b, delta=1e-8 * abs(a))

    def test_manufactured_solution_writes_its_errors_per_cell(self):
        # Each level's error field goes to vtk/ for ParaView, holes at zero,
        # with iblank, so a band of large error at a fringe can be seen.
        import vtk
        out = self.tmp / "mms"
        r = run("run", SOURCE / "cases/verification/mms-overset.yaml", "--out", out,
                "--set", "grids.background.generator.cells=[8,8,1]",
                "--set", "grids.patch.generator.cells=[6,6,1]", "--set", "time.steps=3")
        self.assertEqual(r.returncode, 0, r.stderr)
        levels = json.loads((out / "summary.json").read_text())["flow"]["levels"]
        for k, level in enumerate(levels):
            reader = vtk.vtkXMLUnstructuredGridReader()
            reader.SetFileName(str(out / "vtk" / f"mms_error_level{k}.vtu"))
            reader.Update()
            data = reader.GetOutput()
            self.assertEqual(data.GetNumberOfCells(), level["cells"])
            cells = data.GetCellData()
            error = cells.GetArray("error_velocity")
            iblank = cells.GetArray("iblank")
            largest = max(sum(c * c for c in error.GetTuple3(i)) ** 0.5
                          for i in range(data.GetNumberOfCells()))
            self.assertAlmostEqual(largest, level["error_u_linf"], delta=1e-12 * largest)
            for i in range(data.GetNumberOfCells()):
                if iblank.GetValue(i) == 0:
                    self.assertEqual(error.GetTuple3(i), (0.0, 0.0, 0.0))
            self.assertIsNotNone(cells.GetArray("error_pressure"))

    def test_a_wall_shared_by_two_grids_is_counted_once(self):
        # Poiseuille channel whose bottom wall is also the bottom of a finer
        # patch grid over a quarter of it. Summed over both grids, the bottom
        # drag must be the single grid's. The split between the grids is
        # stair-stepped at the background's cell size (one cell at each end
        # of the patch is 1.25 % of the wall), hence 2 %; counting the shared
        # quarter twice, or the background's hole values, would give +25 % or
        # more. Where both grids solve over the patch (a wide overlap, or no
        # implicit hole cutting at all) the patch, finer, still has the wall
        # (a margin of 0.25 gave +11 % before field cells could be outranked).
        case = SOURCE / "cases/verification/channel-wall-overset.yaml"
        text = case.read_text()
        single = self.tmp / "single.yaml"
        start, end = text.index("  - name: patch"), text.index("\nflow:")
        single.write_text(text[:start] + text[end + 1:])
        drag, top = {}, {}
        wide = ("--set", "assembly.volume_ratio_margin=0.1")
        both = ("--set", "assembly.implicit_hole_cutting=false")
        for name, path, extra, ranks in (("overset", case, (), None), ("single", single, (), None),
                                         ("wide", case, wide, None), ("both", case, both, None),
                                         ("wide on 2 ranks", case, wide, 2)):
            out = self.tmp / name.replace(" ", "-")
            r = run("run", path, "--out", out, *extra, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = (out / "history.csv").read_text().splitlines()
            last = dict(zip(rows[0].split(","), map(float, rows[-1].split(","))))
            # Patches are "<grid>/<patch>" on a composite grid, "<patch>" alone.
            drag[name] = sum(v for k, v in last.items()
                             if k.startswith("force_viscous_x_") and k.endswith("y_min"))
            top[name] = sum(v for k, v in last.items()
                            if k.startswith("force_viscous_x_") and k.endswith("y_max"))
        self.assertGreater(drag["single"], 0.0)
        for name in ("overset", "wide", "both"):
            self.assertAlmostEqual(drag[name] / drag["single"], 1.0, delta=0.02, msg=name)
        # Which cells are outranked is decided on whole grids: two ranks give
        # the one-rank split between the grids.
        self.assertAlmostEqual(drag["wide on 2 ranks"], drag["wide"], delta=1e-6 * drag["wide"])
        # The top wall is on one grid only: the same in every run.
        for name in ("overset", "wide", "both"):
            self.assertAlmostEqual(top[name] / top["single"], 1.0, delta=0.01, msg=name)


if __name__ == "__main__":
    unittest.main()
