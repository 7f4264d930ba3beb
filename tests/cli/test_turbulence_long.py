"""The TMR flat plate on the case's own grid (96 x 80 cells, y+ about 0.7),
converged: Cf at x = 0.97 and the plate's drag within 2 % of TMR's
finest-grid SST answer (issue 6), about five minutes on one core; and with
wall functions at first-cell y+ 30, 60 and 120, Cf within 5 % of the
resolved answer, a minute or two each; and DARPA SUBOFF's resistance at
model and full scale (SuboffLongTest)."""
import json
import pathlib
import shutil
import tempfile
import unittest

from test_cli import LONG_TIMEOUT, run
from test_turbulence import FLAT_PLATE, RESOLVED_CF, SUBOFF, SUBOFF_FULL_SCALE, WALL_FUNCTIONS


class FlatPlateLongTest(unittest.TestCase):
    def test_flat_plate_within_two_percent_of_tmr(self):
        # Measured when this was written: Cf -0.54 %, Cd -0.53 %.
        tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-sst-long-"))
        try:
            r = run("run", FLAT_PLATE, "--out", tmp / "plate", timeout=LONG_TIMEOUT)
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
                r = run("run", case, "--out", out, timeout=LONG_TIMEOUT)
                self.assertEqual(r.returncode, 0, r.stderr)
                flow = json.loads((out / "summary.json").read_text())["flow"]
                self.assertLess(abs(flow["cf_at_0p97"] - RESOLVED_CF) / RESOLVED_CF, 0.05, (y_plus, flow))
                self.assertLess(abs(flow["y_plus_at_station"] - y_plus) / y_plus, 0.25, (y_plus, flow))
        finally:
            shutil.rmtree(tmp, ignore_errors=True)


class SuboffLongTest(unittest.TestCase):
    """DARPA SUBOFF's bare hull converged: at the 5.92-knot tow (Re 1.32e7)
    against Liu & Huang's measured C_T (issue 6: within 5 %), about five
    minutes on one core; at full scale (Re 1e9) against the ITTC-1957 line
    times the towing tank's form factor, about twelve."""

    def run_case(self, case):
        tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-suboff-long-"))
        try:
            r = run("run", case, "--out", tmp / "out", "--set", "output.vtk=false",
                    timeout=LONG_TIMEOUT)
            self.assertEqual(r.returncode, 0, r.stderr)
            return json.loads((tmp / "out/summary.json").read_text())["flow"]
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_model_scale_resistance_within_five_percent_of_the_tow(self):
        # Measured when this was written: C_T 0.0031689, +0.60 %.
        flow = self.run_case(SUBOFF)
        self.assertLess(abs(flow["ct_error"]), 0.05, flow)
        # Friction near the ITTC-1957 line (the hull's form adds pressure).
        self.assertLess(abs(flow["ct_friction"] / flow["cf_ittc57"] - 1), 0.05, flow)

    # The issue sets no target at full scale, only the trend; the bound (10 %
    # of (1 + k) C_F) was set before the first run. Measured when this was
    # written: C_T 0.0017845, +5.85 %, friction +2.0 % of the line (before
    # k and omega took Euler where BDF2 would go negative: -33.9 %).
    def test_full_scale_resistance_follows_the_ittc_line(self):
        flow = self.run_case(SUBOFF_FULL_SCALE)
        self.assertLess(flow["ct"], 0.0031689)  # falls with Re (model scale above)
        self.assertLess(abs(flow["ct_ittc57_error"]), 0.10, flow)
        self.assertLess(abs(flow["ct_friction"] / flow["cf_ittc57"] - 1), 0.05, flow)


if __name__ == "__main__":
    unittest.main()
