"""The flow solver against Ghia et al. (1982) at CI resolution, and 1 vs 2 ranks.

The bounds here are for the coarse grids CI can afford and were set from the
issue's 129² targets (0.01 at Re = 100), not from our own results; the
full-resolution runs are in test_flow_long.py (ctest label `long`).
"""
import re
import unittest

from flow_cases import run_case, run_case_with_output

COARSE = "grids.cavity.generator.cells=[32,32,1]"
# mms-overset's fast version: background 8^2 to 32^2, patch 6^2 to 24^2.
OVERSET_COARSE = ("grids.background.generator.cells=[8,8,1]", "grids.patch.generator.cells=[6,6,1]")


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

    def test_skewed(self):
        self.check_orders("verification/mms-steady-skewed.yaml")

    def test_orders_from_an_unconverged_level_are_flagged(self):
        # 20 SIMPLE iterations are far from converged: the summary says so and
        # the log warns that the orders are not the scheme's.
        summary, r = run_case_with_output("verification/mms-steady.yaml",
                                          "grids.box.generator.cells=[8,8,1]", "time.steps=20")
        self.assertFalse(summary["flow"]["all_levels_converged"], summary["flow"])
        self.assertIn("these orders are not the scheme's", r.stdout + r.stderr)

    def test_overset_curvilinear_patch(self):
        # Issue 4's thresholds for velocity on overlapping grids: >= 1.8 in L2,
        # >= 1.5 in Linf (background 8^2 to 32^2, patch 6^2 to 24^2).
        flow = run_case("verification/mms-overset.yaml", *OVERSET_COARSE)["flow"]
        self.assertTrue(flow["all_levels_converged"], flow)
        self.assertGreaterEqual(flow["observed_order_u_l2"], 1.8, flow)
        self.assertGreaterEqual(flow["observed_order_u_linf"], 1.5, flow)
        self.check_composite_norm(flow)

    def check_composite_norm(self, flow):
        # The norms count each point of the unit square (0.01 m thick) once,
        # on the grid that solves it, so their volume is the domain's to
        # within the jagged edge between the grids (receptors and the overlap
        # counted too would add the fringe bands, or the whole overlap).
        for level in flow["levels"]:
            self.assertAlmostEqual(level["norm_volume"] / 0.01, 1.0, delta=0.02, msg=level)

    def test_overset_norms_count_a_wide_overlap_once(self):
        # At a margin of 0.25 both grids' cells stay field over much of the
        # patch (its cells are 0.28 of the background's in area at 6^2 in 8^2).
        flow = run_case("verification/mms-overset.yaml", *OVERSET_COARSE,
                        "assembly.volume_ratio_margin=0.25")["flow"]
        self.check_composite_norm(flow)


class CavityTest(unittest.TestCase):
    def test_re100_coarse_converges_and_matches_ghia(self):
        s = run_case("verification/cavity-re100.yaml", COARSE)
        flow = s["flow"]
        self.assertTrue(flow["converged"], flow)
        self.assertLess(flow["final_continuity_error"], 1e-10)
        self.assertLessEqual(flow["ghia_max_abs_error_u"], 0.01)
        self.assertLessEqual(flow["ghia_max_abs_error_v"], 0.01)

    def test_two_ranks_give_the_one_rank_answer(self):
        # 60 SIMPLE iterations are short of convergence, where each pressure
        # solve's tolerance still shows: they are taken to 1e-6 here (steady
        # runs stop them at 0.01 by default).
        tight = "solver.pressure.intermediate_relative_tolerance=1e-6"
        one = run_case("verification/cavity-re100.yaml", COARSE, "time.steps=60", tight)["flow"]
        two = run_case("verification/cavity-re100.yaml", COARSE, "time.steps=60", tight,
                       ranks=2)["flow"]
        for key in ("ghia_max_abs_error_u", "ghia_max_abs_error_v"):
            self.assertAlmostEqual(one[key], two[key], delta=1e-6, msg=key)
        # Same iterates to solver tolerance: the residual histories agree closely.
        self.assertAlmostEqual(one["final_residual_u"], two["final_residual_u"],
                               delta=1e-3 * one["final_residual_u"])


class WallShearTest(unittest.TestCase):
    """Which fixed-velocity faces take the second-order viscous flux
    (solver.second_order_wall_gradient): the log says, so a user comparing
    grids knows where the two-point difference is left."""

    def faces(self, case, *overrides):
        _, r = run_case_with_output(case, *overrides, "time.steps=2")
        m = re.search(r"viscous flux second order at (\d+) of (\d+) fixed-velocity faces", r.stdout)
        self.assertIsNotNone(m, r.stdout[-2000:])
        return int(m.group(1)), int(m.group(2))

    def test_orthogonal_walls_take_it_everywhere(self):
        self.assertEqual(self.faces("verification/cavity-re100.yaml", COARSE), (128, 128))

    def test_sheared_wall_cells_keep_the_two_point_difference(self):
        second, faces = self.faces("verification/cavity-re100.yaml", COARSE,
                                   "grids.cavity.generator.distortion=0.1")
        self.assertEqual(faces, 128)
        self.assertLess(second, faces / 2)

    def test_it_can_be_turned_off(self):
        self.assertEqual(self.faces("verification/cavity-re100.yaml", COARSE,
                                    "solver.second_order_wall_gradient=false"), (0, 128))

    def test_turbulent_runs_keep_the_two_point_difference(self):
        second, faces = self.faces("verification/flat-plate-sst.yaml")
        self.assertEqual(second, 0)
        self.assertGreater(faces, 0)


class TaylorGreenTest(unittest.TestCase):
    def test_bdf2_is_second_order_in_time(self):
        # The case's 64² cells (10 s): the Rhie-Chow flux carries an O(h² dt)
        # term, through the momentum diagonal, that masks the temporal order
        # on coarser grids. 16² gave 1.1; 32² gave 1.91 until the walls'
        # second-order viscous flux enlarged the wall cells' diagonal, 1.67
        # since (64²: 2.015, and 2.018 with the two-point wall flux).
        flow = run_case("verification/taylor-green.yaml")["flow"]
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


    def test_re100_sheds_periodically_at_ci_resolution(self):
        # A 48 x 60 O-grid (2880 cells) and dt = 0.05: coarse enough for CI,
        # so this checks that shedding starts from the seeded vortex, becomes
        # periodic and is measured; it gives St 0.152 and Cd 1.28, a few per
        # cent under the references. The accuracy check is the full case in
        # test_flow_long.py.
        flow = run_case("verification/cylinder-re100.yaml", "grids.cylinder.generator.n_around=48",
                        "grids.cylinder.generator.growth_ratio=1.12", "time.dt=0.05", "time.steps=3000",
                        "verification.analysis_start=90")["flow"]
        self.assertGreaterEqual(flow["shedding_periods"], 6)
        self.assertGreater(flow["cl_amplitude"], 0.2)
        self.assertTrue(0.14 <= flow["strouhal"] <= 0.18, flow["strouhal"])
        self.assertTrue(1.2 <= flow["cd_mean"] <= 1.45, flow["cd_mean"])


class FailureTest(unittest.TestCase):
    # SIMPLE without under-relaxation at Re = 1.6e4 on 16²: diverges within a few steps.
    DIVERGING = ["grids.cavity.generator.cells=[16,16,1]", "solver.velocity_relaxation=1",
                 "solver.pressure_relaxation=1", "flow.kinematic_viscosity=1e-6", "time.steps=200"]

    def check_diverging_run(self, ranks):
        import json
        import pathlib
        import shutil
        import tempfile

        from test_cli import SOURCE, run
        out = pathlib.Path(tempfile.mkdtemp(prefix="oversea-diverge-"))
        try:
            args = ["run", SOURCE / "cases/verification/cavity-re100.yaml", "--out", out]
            for o in self.DIVERGING:
                args += ["--set", o]
            r = run(*args, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 3, r.stderr)
            # The message names the step, the field and where it blew up.
            self.assertRegex(r.stderr, r"velocity diverged: \|u\| = [0-9.e+]+ m/s, above solver.velocity_limit 100 m/s, "
                                       r"in cell \d+ at \([-0-9., ]+\) at step \d+")
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(summary["status"], "failed")
            self.assertEqual(summary["exit_status"], 3)
            pvd = out / "vtk" / "cavity_last_good_flow.pvd"
            self.assertTrue(pvd.exists())
            self.assertIn("cavity_last_good", pvd.read_text())
            self.assertTrue((out / "history.csv").exists())
        finally:
            shutil.rmtree(out, ignore_errors=True)

    def test_diverging_run_exits_3_and_keeps_the_last_good_fields(self):
        self.check_diverging_run(None)

    def test_diverging_run_on_two_ranks_stops_every_rank(self):
        # A blow-up seen by one rank must stop both, with the cell named once.
        self.check_diverging_run(2)

    def run_with_solver_options(self, solver_yaml):
        import pathlib
        import shutil
        import tempfile

        from test_cli import SOURCE, run
        tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-petsc-options-"))
        try:
            text = (SOURCE / "cases/verification/cavity-re100.yaml").read_text()
            self.assertIn("\nsolver:\n", text)
            case = tmp / "case.yaml"
            case.write_text(text.replace("\nsolver:\n", "\nsolver:\n" + solver_yaml, 1))
            shutil.copytree(SOURCE / "cases/verification/data", tmp / "data")
            return run("run", case, "--out", tmp / "out", "--set", "grids.cavity.generator.cells=[8,8,1]",
                       "--set", "time.steps=2"), run("check", case), case
        finally:
            shutil.rmtree(tmp, ignore_errors=True)

    def test_petsc_rejected_option_value_is_a_case_error_at_its_line(self):
        ran, checked, case = self.run_with_solver_options(
            "  pressure:\n    extra_options: {pc_hypre_boomeramg_strong_threshold: abc}\n")
        for r in (ran, checked):
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertRegex(r.stderr, re.escape(str(case)) + r":\d+:\d+: solver.pressure.extra_options: PETSc rejects")
            self.assertIn("abc", r.stderr)

    def test_unknown_solver_type_is_reported_by_check_at_its_line(self):
        ran, checked, case = self.run_with_solver_options("  momentum:\n    pc_type: ilux\n")
        for r in (ran, checked):
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertRegex(r.stderr, re.escape(str(case)) + r":\d+:\d+: solver.momentum.pc_type: unknown preconditioner 'ilux'")

    def test_misspelt_petsc_option_is_reported_after_the_first_solve(self):
        ran, _, case = self.run_with_solver_options(
            "  pressure:\n    extra_options: {pc_hypre_boomeramg_strong_treshold: 0.5}\n")
        self.assertEqual(ran.returncode, 2, ran.stderr)
        self.assertRegex(ran.stderr, re.escape(str(case)) + r":\d+:\d+: solver.pressure.extra_options: not used by PETSc")
        self.assertIn("strong_treshold", ran.stderr)

    def test_another_krylov_method_drops_the_gmres_restart_of_the_defaults(self):
        # The pressure defaults restart GMRES after 100 iterations; with
        # BiCGStab that option would be unused, which is an error.
        ran, checked, _ = self.run_with_solver_options("  pressure:\n    ksp_type: bcgs\n")
        for r in (ran, checked):
            self.assertEqual(r.returncode, 0, r.stderr)


class CaseKeyErrorsTest(unittest.TestCase):
    """The flow keys added with the cylinder and overset cases reject bad values at their line."""

    def check_error(self, case, override, *expected):
        from test_cli import SOURCE, run
        r = run("check", SOURCE / "cases" / case, "--set", override)
        self.assertEqual(r.returncode, 2, r.stderr)
        for e in expected:
            self.assertIn(e, r.stderr)

    def test_pressure_probes_need_two_points(self):
        self.check_error("verification/schaefer-turek-2d1.yaml", "verification.pressure_probes=[0.15,0.2,0.0]",
                         "verification.pressure_probes: expected two points", "got 3 numbers")

    def test_parabolic_profile_needs_a_span(self):
        self.check_error("verification/schaefer-turek-2d1.yaml",
                         "grids.channel.patches.x_min.profile.to=[0.0,0.0,0.0]",
                         "profile.to: must differ from 'from'")

    def test_initial_vortex_needs_a_positive_core(self):
        self.check_error("verification/cylinder-re100.yaml", "flow.initial_vortex.core_radius=0",
                         "flow.initial_vortex.core_radius")

    def test_velocity_limit_must_be_positive(self):
        self.check_error("verification/cavity-re100.yaml", "solver.velocity_limit=-1", "solver.velocity_limit")


class ImpulsiveStartTest(unittest.TestCase):
    """A uniform stream started against a body: until the step converges,
    the flux pours into the cells at the nose through faces whose
    neighbours' walls block it. SIMPLEC's V/(A + sum a_N) carried that
    continuity error and turned negative once it outweighed V/dt, and the
    pressure solve failed at the first step (the appended submarine above
    dt = 0.01 s; once warm it ran at 0.2 s)."""

    def test_appended_submarine_starts_from_rest_at_a_large_step(self):
        flow = run_case("interaction/submarine-appended.yaml", "time.dt=0.2", "time.steps=2")["flow"]
        self.assertEqual(flow["steps"], 2)
        self.assertLess(flow["max_continuity_error"], 1e-6)
        self.assertLess(flow["max_fringe_imbalance"], 0.05)

    def test_bounded_convection_starts_a_hull_without_relaxation(self):
        # The same inflow also sits in the momentum diagonal, sum of outflows
        # rather than of inflows: at SUBOFF's nose H/A then exceeded the
        # stream a hundredfold in the first iteration (unrelaxed, dt 0.02 s).
        # Taking the net outflow off the diagonal (u.grad u) keeps the row
        # dominant; nothing changes once the fluxes conserve mass.
        case = "validation/suboff-bare-hull.yaml"
        common = ("time.steps=2", "output.vtk=false", "solver.convection=linear-upwind")
        flow = run_case(case, *common)["flow"]
        self.assertEqual(flow["steps"], 2)
        self.assertLess(flow["max_continuity_error"], 1e-4)
        with self.assertRaisesRegex(AssertionError, r"failed \(3\)[\s\S]*velocity diverged"):
            run_case(case, *common, "solver.bounded_convection=false")


if __name__ == "__main__":
    unittest.main()
