"""The flow solver against Ghia et al. (1982) at CI resolution, and 1 vs 2 ranks.

The bounds here are for the coarse grids CI can afford and were set from the
issue's 129² targets (0.01 at Re = 100), not from our own results; the
full-resolution runs are in test_flow_long.py (ctest label `long`).
"""
import unittest

from flow_cases import run_case

COARSE = "grids.cavity.generator.cells=[32,32,1]"


class CavityTest(unittest.TestCase):
    def test_re100_coarse_converges_and_matches_ghia(self):
        s = run_case("verification/cavity-re100.yaml", COARSE)
        flow = s["flow"]
        self.assertTrue(flow["converged"], flow)
        self.assertLess(flow["final_continuity_error"], 1e-10)
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.01)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.01)

    def test_two_ranks_give_the_one_rank_answer(self):
        one = run_case("verification/cavity-re100.yaml", COARSE, "time.steps=60")["flow"]
        two = run_case("verification/cavity-re100.yaml", COARSE, "time.steps=60", ranks=2)["flow"]
        for key in ("ghia_max_abs_error_u", "ghia_max_abs_error_v"):
            self.assertAlmostEqual(one[key], two[key], delta=1e-6, msg=key)
        # Same iterates to solver tolerance: the residual histories agree closely.
        self.assertAlmostEqual(one["final_residual_u"], two["final_residual_u"],
                               delta=1e-3 * one["final_residual_u"])


if __name__ == "__main__":
    unittest.main()
