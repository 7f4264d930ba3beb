"""Full-resolution lid-driven cavities against Ghia et al. (1982): the issue's
targets at 129² cells, |u − u_ref| and |v − v_ref| ≤ 0.01 at Re = 100 and ≤ 0.02
at Re = 1000 (velocity over lid speed). Minutes each: ctest label `long`."""
import json
import pathlib
import shutil
import subprocess
import tempfile
import unittest

from flow_cases import run_case
from test_cli import LONG_TIMEOUT, OVERSEA, SOURCE


class ManufacturedSolutionFullTest(unittest.TestCase):
    def test_orders_on_32_64_128(self):
        for case in ("verification/mms-steady.yaml", "verification/mms-steady-stretched.yaml",
                     "verification/mms-steady-skewed.yaml"):
            flow = run_case(case, timeout=LONG_TIMEOUT)["flow"]
            for key in ("observed_order_u_l2", "observed_order_u_linf", "observed_order_p_l2",
                        "observed_order_p_linf"):
                self.assertGreaterEqual(flow[key], 1.8, f"{case}: {key} = {flow[key]}")


    def test_overset_orders_on_32_64_128(self):
        flow = run_case("verification/mms-overset.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertTrue(flow["all_levels_converged"], flow)
        self.assertGreaterEqual(flow["observed_order_u_l2"], 1.8, flow)
        self.assertGreaterEqual(flow["observed_order_u_linf"], 1.5, flow)


class TaylorGreenFullTest(unittest.TestCase):
    def test_order_in_time_on_64(self):
        flow = run_case("verification/taylor-green.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertGreaterEqual(flow["observed_order_time"], 1.9)


class CylinderFullTest(unittest.TestCase):
    def test_re40(self):
        flow = run_case("verification/cylinder-re40.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertTrue(1.50 <= flow["cd"] <= 1.58, flow["cd"])
        self.assertTrue(2.10 <= flow["recirculation_length"] <= 2.35, flow["recirculation_length"])


    def test_re100_shedding(self):
        # References (shared/reference/cylinder_unbounded.json): mean Cd 1.31-1.35,
        # Cl amplitude 0.32-0.34, St 0.163-0.166.
        flow = run_case("verification/cylinder-re100.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertGreaterEqual(flow["shedding_periods"], 10)
        self.assertTrue(1.31 <= flow["cd_mean"] <= 1.35, flow["cd_mean"])
        self.assertTrue(0.32 <= flow["cl_amplitude"] <= 0.34, flow["cl_amplitude"])
        self.assertTrue(0.163 <= flow["strouhal"] <= 0.166, flow["strouhal"])


class SphereFullTest(unittest.TestCase):
    def test_re100_overset_drag_within_2_percent(self):
        # Clift, Grace & Weber's Cd = 1.087 at Re = 100 (shared/reference/
        # sphere_drag.json): the issue asks for 2 % with the far field >= 15 D
        # away. Some 20-40 min on one core, longer than run()'s timeout.
        out = pathlib.Path(tempfile.mkdtemp(prefix="oversea-sphere-"))
        try:
            r = subprocess.run([OVERSEA, "run", str(SOURCE / "cases/verification/sphere-re100-overset.yaml"),
                                "--out", str(out)], capture_output=True, text=True, timeout=5400)
            self.assertEqual(r.returncode, 0, f"{r.stdout[-3000:]}\n{r.stderr}")
            summary = json.loads((out / "summary.json").read_text())
        finally:
            shutil.rmtree(out, ignore_errors=True)
        flow = summary["flow"]
        self.assertEqual(summary["assembly"]["orphans"], 0)
        self.assertTrue(flow["converged"], flow)
        self.assertLessEqual(abs(flow["cd"] - 1.087), 0.02 * 1.087, flow)
        self.assertLess(abs(flow["cy"]), 1e-4, flow)
        self.assertLess(abs(flow["cz"]), 1e-4, flow)


class CavityFullTest(unittest.TestCase):
    def test_re100_129(self):
        flow = run_case("verification/cavity-re100.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.01)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.01)

    def test_re1000_129(self):
        flow = run_case("verification/cavity-re1000.yaml", timeout=LONG_TIMEOUT)["flow"]
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.02)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.02)


if __name__ == "__main__":
    unittest.main()
