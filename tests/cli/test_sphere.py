"""The Re = 100 sphere on overset grids (cases/verification/sphere-re100-overset.yaml)
at the resolution CI can afford: 3-D hole cutting through the command, and the
drag against Clift, Grace & Weber's correlation, Cd = 1.087
(shared/reference/sphere_drag.json). The full-resolution run, within 2 %, is in
test_flow_long.py (label `long`)."""
import csv
import json
import pathlib
import shutil
import tempfile
import unittest

from test_cli import SOURCE, run

CASE = SOURCE / "cases/verification/sphere-re100-overset.yaml"
CD_REFERENCE = 1.087

# The case file's fast version (its header comment lists the same keys).
FAST = [
    "grids.sphere.generator.n_per_edge=10",
    "grids.sphere.generator.first_cell_height=0.01",
    "grids.sphere.generator.growth_ratio=1.25",
    "grids.background.generator.cells=[33,30,30]",
    "grids.background.generator.stretching.x.core_cells=17",
    "grids.background.generator.stretching.y.core_cells=14",
    "grids.background.generator.stretching.z.core_cells=14",
    "time.tolerance=1e-5",
]

# Measured (2026-12-13): Cd 1.107 here, 1.090 on the full grid (+1.9 % and
# +0.3 % against 1.087); the coarse grid's drag is high, as numerical
# diffusion lowers the effective Reynolds number. The band, 4 % each side of
# the reference, admits about twice this grid's own error (a change of scheme,
# limiter or fringe treatment moved it by 0.3 % already) and still fails for
# what the test is for: the drag changes by 5 % for a 10 % error in the
# effective Reynolds number (Clift, Grace & Weber: Cd(90) = 1.147,
# Cd(110) = 1.036), and by far more for a lost pressure or viscous part
# (each about half), a wrong reference area or broken receptor rows.
CD_BAND = (0.96 * CD_REFERENCE, 1.04 * CD_REFERENCE)


class SphereOversetTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-sphere-"))
        args = ["run", CASE, "--out", cls.tmp]
        for o in FAST:
            args += ["--set", o]
        cls.result = run(*args)
        summary = cls.tmp / "summary.json"
        cls.summary = json.loads(summary.read_text()) if summary.exists() else {}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def setUp(self):
        self.assertEqual(self.result.returncode, 0,
                         f"{self.result.stdout[-3000:]}\n{self.result.stderr}")

    def test_background_is_cut_inside_the_sphere_without_orphans(self):
        a = self.summary["assembly"]
        self.assertEqual(a["orphans"], 0)
        background, sphere = a["grids"]
        self.assertEqual((background["name"], sphere["name"]), ("background", "sphere"))
        # Cells whose centre lies inside the sphere, and around them the cells
        # the finer O-grid takes over; a fringe of receptors between.
        self.assertGreater(background["body_hole"], 0)
        self.assertGreater(background["hole"], background["body_hole"])
        self.assertGreater(background["receptor"], 0)
        # The O-grid is finest everywhere it reaches: nothing of it is cut, and
        # its outer shell (6·10² cells) takes its values from the background.
        self.assertEqual(sphere["hole"], 0)
        self.assertEqual(sphere["receptor"], 600)
        self.assertEqual(sphere["orphan"], 0)

    def test_drag_is_near_the_correlation(self):
        flow = self.summary["flow"]
        self.assertTrue(flow["converged"], flow)
        self.assertAlmostEqual(flow["reynolds"], 100.0, places=9)
        self.assertAlmostEqual(flow["cd_correlation"], CD_REFERENCE, delta=5e-4)
        self.assertAlmostEqual(flow["cd"], flow["cd_pressure"] + flow["cd_viscous"], delta=1e-12)
        # At Re = 100 both parts are of the same size (measured 0.53 and 0.58
        # here, 0.51 and 0.58 on the full grid).
        self.assertGreater(flow["cd_pressure"], 0.3)
        self.assertGreater(flow["cd_viscous"], 0.3)
        # The band is explained at CD_BAND.
        self.assertGreaterEqual(flow["cd"], CD_BAND[0], flow)
        self.assertLessEqual(flow["cd"], CD_BAND[1], flow)

    def test_no_lateral_force_on_the_symmetric_flow(self):
        # Steady flow at Re = 100 is axisymmetric and both grids are mirror
        # symmetric in y and z, so the lateral force is zero up to the linear
        # solvers' tolerances (measured |Cy|, |Cz| < 1e-5); a sign error in a
        # face normal or an interpolation weight gives O(0.1).
        flow = self.summary["flow"]
        self.assertLess(abs(flow["cy"]), 1e-4, flow)
        self.assertLess(abs(flow["cz"]), 1e-4, flow)

    def test_history_records_the_drag_every_iteration(self):
        with open(self.tmp / "history.csv") as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), self.summary["flow"]["steps"])
        for key in ("cd", "cd_pressure", "cd_viscous", "cy", "cz"):
            self.assertAlmostEqual(float(rows[-1][key]), self.summary["flow"][key],
                                   delta=1e-5 * abs(self.summary["flow"]["cd"]), msg=key)


if __name__ == "__main__":
    unittest.main()
