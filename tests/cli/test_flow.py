"""The flow solver against Ghia et al. (1982) at CI resolution, and 1 vs 2 ranks.

The bounds here are for the coarse grids CI can afford and were set from the
issue's 129² targets (0.01 at Re = 100), not from our own results; the
full-resolution runs are in test_flow_long.py (ctest label `long`).
"""
import unittest

from flow_cases import run_case

COARSE = "grids.cavity.generator.cells=[32,32,1]"


class ManufacturedSolutionTest(unittest.TestCase):
    """Second order in space, for velocity and pressure, in L2 and Linf (the
    issue's threshold 1.8), from grids of 8², 16² and 32² cells."""

    def check_orders(self, case):
        flow = run_case(case, "grids.box.generator.cells=[8,8,1]")["flow"]
        self.assertTrue(flow["all_levels_converged"], flow)
        for key in ("observed_order_u_l2", "observed_order_u_linf", "observed_order_p_l2", "observed_order_p_linf"):
            self.assertGreaterEqual(flow[key], 1.8, f"{key} = {flow[key]}")
        errors = [level["error_u_l2"] for level in flow["levels"]]
        self.assertLess(errors[-1], errors[0] / 10)

    def test_cartesian(self):
        self.check_orders("verification/mms-steady.yaml")

    def test_stretched(self):
        self.check_orders("verification/mms-steady-stretched.yaml")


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


class TaylorGreenTest(unittest.TestCase):
    def test_bdf2_is_second_order_in_time(self):
        # 32² cells: the Rhie-Chow flux carries an O(h² dt) term that would
        # mask the temporal order on a coarser grid (16² gives 1.1).
        flow = run_case("verification/taylor-green.yaml", "grids.box.generator.cells=[32,32,1]")["flow"]
        self.assertGreaterEqual(flow["observed_order_time"], 1.8)


class CylinderTest(unittest.TestCase):
    def test_re40_drag_and_wake_within_the_reference_spread(self):
        # References: Cd 1.50-1.58, L/D 2.10-2.35 (shared/reference/cylinder_unbounded.json).
        flow = run_case("verification/cylinder-re40.yaml", "grids.cylinder.generator.n_around=64")["flow"]
        self.assertTrue(flow["converged"], flow)
        self.assertGreaterEqual(flow["cd"], 1.50)
        self.assertLessEqual(flow["cd"], 1.58)
        self.assertGreaterEqual(flow["recirculation_length"], 2.10)
        self.assertLessEqual(flow["recirculation_length"], 2.35)
        self.assertLess(abs(flow["cl"]), 1e-6)


class FailureTest(unittest.TestCase):
    def test_diverging_run_exits_3_and_keeps_the_last_good_fields(self):
        import json
        import pathlib
        import shutil
        import tempfile

        from test_cli import SOURCE, run
        out = pathlib.Path(tempfile.mkdtemp(prefix="oversea-diverge-"))
        try:
            # SIMPLE without under-relaxation at Re = 1.6e4 on 16²: diverges within a few steps.
            r = run("run", SOURCE / "cases/verification/cavity-re100.yaml", "--out", out,
                    "--set", "grids.cavity.generator.cells=[16,16,1]", "--set", "solver.velocity_relaxation=1",
                    "--set", "solver.pressure_relaxation=1", "--set", "flow.kinematic_viscosity=1e-6",
                    "--set", "time.steps=200")
            self.assertEqual(r.returncode, 3, r.stderr)
            self.assertIn("at step", r.stderr)
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(summary["status"], "failed")
            self.assertEqual(summary["exit_status"], 3)
            self.assertTrue((out / "vtk" / "cavity_last_good_flow.pvd").exists())
            self.assertTrue((out / "history.csv").exists())
        finally:
            shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    unittest.main()
