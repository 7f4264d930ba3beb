"""The TMR flat plate on the case's own grid (96 x 80 cells, y+ about 0.7),
converged: Cf at x = 0.97 and the plate's drag within 2 % of TMR's
finest-grid SST answer (issue 6). About five minutes on one core."""
import json
import pathlib
import shutil
import tempfile
import unittest

from test_cli import run
from test_turbulence import FLAT_PLATE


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


if __name__ == "__main__":
    unittest.main()
