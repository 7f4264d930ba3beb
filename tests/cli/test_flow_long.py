"""Full-resolution lid-driven cavities against Ghia et al. (1982): the issue's
targets at 129² cells, |u − u_ref| and |v − v_ref| ≤ 0.01 at Re = 100 and ≤ 0.02
at Re = 1000 (velocity over lid speed). Minutes each: ctest label `long`."""
import unittest

from flow_cases import run_case


class CavityFullTest(unittest.TestCase):
    def test_re100_129(self):
        flow = run_case("verification/cavity-re100.yaml")["flow"]
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.01)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.01)

    def test_re1000_129(self):
        flow = run_case("verification/cavity-re1000.yaml")["flow"]
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.02)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.02)


if __name__ == "__main__":
    unittest.main()
