"""The TMR flat plate on the case's own grid (96 x 80 cells, y+ about 0.7),
converged: Cf at x = 0.97 and the plate's drag within 2 % of TMR's
finest-grid SST answer (issue 6), about five minutes on one core; and with
wall functions at first-cell y+ 30, 60 and 120, Cf within 5 % of the
resolved answer, a minute or two each."""
import json
import pathlib
import shutil
import tempfile
import unittest

from test_cli import run
from test_turbulence import FLAT_PLATE, RESOLVED_CF, WALL_FUNCTIONS


class FlatPlateLongTest(unittest.TestCase):
    def test_flat_plate_within_two_percent_of_tmr(self):
        # Measured when this was written: Cf -0.54 %, Cd -0.53 %.
        tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-sst-long-"))
        try:
            r = run("run", FLAT_PLATE, "--out", tmp / "plate")
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((tmp / "plate/summary.json").read_text())["flow"]
            self.assertLess(abs(flow["cf_error"]), 0.02, flow)
            self.assertLess(abs(flow["cd_error"]), 0.02, flow)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


    def test_wall_functions_within_five_percent_of_the_resolved_answer(self):
        # Measured when this was written (Cf vs the resolved 0.0026763):
        # y+ 30: 0.00270374 (+1.0 %), y+ 60: 0.00269272 (+0.6 %),
        # y+ 120: 0.00271398 (+1.4 %).
        tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-wallfn-long-"))
        try:
            for y_plus, case in WALL_FUNCTIONS.items():
                out = tmp / f"y{y_plus}"
                r = run("run", case, "--out", out)
                self.assertEqual(r.returncode, 0, r.stderr)
                flow = json.loads((out / "summary.json").read_text())["flow"]
                self.assertLess(abs(flow["cf_at_0p97"] - RESOLVED_CF) / RESOLVED_CF, 0.05, (y_plus, flow))
                self.assertLess(abs(flow["y_plus_at_station"] - y_plus) / y_plus, 0.25, (y_plus, flow))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
