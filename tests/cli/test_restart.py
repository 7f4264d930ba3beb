"""Checkpoint and restart: a run stopped at a checkpoint and restarted with
`--restart` continues bit for bit (history.csv identical to the run that went
straight through writing the same checkpoints), on 1 and on 2 ranks, for
fixed grids, for grids moving over a background with a prescribed motion, for
a free body re-assembled at every corrector, and for a body held, then
released, in a translating frame, with k-omega SST on moving grids too;
and a restart that cannot work says why."""
import json
import pathlib
import shutil
import tempfile
import unittest

from test_bodies import LIGHT_BODY, OVERSET_BODY
from test_cli import SOURCE, run
from test_moving import COARSE_OSCILLATING, FREESTREAM, OSCILLATING

CASE = SOURCE / "cases/verification/cylinder-re100.yaml"
# k-omega SST from a weak free stream (nu_t a hundredth of nu).
SST = "turbulence={model: sst, k: 1.0e-4, omega: 1.0}"
COARSE = ["grids.cylinder.generator.n_around=32", "grids.cylinder.generator.growth_ratio=1.2"]


class RestartTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-restart-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def oversea(self, out, *sets, restart=None, ranks=None):
        args = ["run", CASE, "--out", self.tmp / out]
        for s in COARSE + list(sets):
            args += ["--set", s]
        if restart:
            args += ["--restart", self.tmp / restart]
        return run(*args, mpi_ranks=ranks)

    def check_bit_for_bit(self, ranks):
        straight = self.oversea("straight", "time.steps=30", "output.checkpoint_interval=15", ranks=ranks)
        self.assertEqual(straight.returncode, 0, straight.stderr)
        first = self.oversea("first", "time.steps=15", ranks=ranks)
        self.assertEqual(first.returncode, 0, first.stderr)
        checkpoint = json.loads((self.tmp / "first/checkpoint/checkpoint.json").read_text())
        self.assertEqual(checkpoint["step"], 15)
        self.assertEqual(checkpoint["ranks"], ranks or 1)
        second = self.oversea("second", "time.steps=30", restart="first", ranks=ranks)
        self.assertEqual(second.returncode, 0, second.stderr)
        self.assertIn("restart from", second.stdout)
        a = (self.tmp / "straight/history.csv").read_text().splitlines()
        b = (self.tmp / "second/history.csv").read_text().splitlines()
        self.assertEqual(len(a), 31)
        # Every row, the restarted steps 16-30 included, to the last digit.
        self.assertEqual(a, b)
        s = json.loads((self.tmp / "second/summary.json").read_text())
        self.assertEqual(s["flow"]["steps"], 30)
        self.assertIn("restarted_from", s)

    def test_restart_continues_bit_for_bit(self):
        self.check_bit_for_bit(None)

    def test_restart_continues_bit_for_bit_on_two_ranks(self):
        self.check_bit_for_bit(2)

    def test_restart_without_checkpoint_names_the_file(self):
        (self.tmp / "empty").mkdir()
        r = self.oversea("out", "time.steps=4", restart="empty")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn(str(self.tmp / "empty/checkpoint/checkpoint.json"), r.stderr)
        self.assertIn("cannot be read", r.stderr)

    def test_restart_on_another_rank_count_is_refused(self):
        first = self.oversea("first", "time.steps=2")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=4", restart="first", ranks=2)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("written on 1 rank(s); restart it on the same number (this run has 2)", r.stderr)

    def test_restart_of_another_grid_is_refused(self):
        first = self.oversea("first", "time.steps=2")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=4", "grids.cylinder.generator.n_around=40", restart="first")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("another grid, resolution or partition", r.stderr)

    def test_restart_of_a_comparison_study_is_refused(self):
        r = run("run", LIGHT_BODY, "--out", self.tmp / "l", "--stop-after", "2")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("compares two runs made side by side", r.stderr)

    def test_stop_after_needs_a_whole_number(self):
        r = run("run", CASE, "--out", self.tmp / "x", "--stop-after", "two")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--stop-after takes a whole number of steps, at least 1; got 'two'", r.stderr)

    def test_restart_of_a_finished_run_asks_for_more_steps(self):
        first = self.oversea("first", "time.steps=3")
        self.assertEqual(first.returncode, 0, first.stderr)
        r = self.oversea("second", "time.steps=3", restart="first")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("is at step 3 and the case ends at step 3: raise time.steps", r.stderr)


def rows_without_timings(path):
    """history.csv's rows with the wall-time columns left out (they differ
    from run to run; everything else must not)."""
    rows = [line.split(",") for line in path.read_text().splitlines()]
    keep = [k for k, name in enumerate(rows[0]) if not name.endswith("_s")]
    return [[row[k] for k in keep] for row in rows]


class MovingRestartTest(unittest.TestCase):
    """A run stopped part way (--stop-after, as a job's time limit would)
    and continued with --restart gives every history row of the run that
    went straight through: positions of the grids, re-assembly, bodies'
    BDF2 levels and all."""

    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-restart-moving-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def check(self, case, sets, steps, stop, ranks=None, columns=()):
        # The same case file for all three runs, checkpoints included (a
        # checkpoint makes the linear solvers' preconditioners start afresh).
        args = [a for s in sets + [f"output.checkpoint_interval={stop}"] for a in ("--set", s)]
        straight = self.tmp / "straight"
        r = run("run", case, "--out", straight, *args, mpi_ranks=ranks)
        self.assertEqual(r.returncode, 0, r.stderr)
        first = self.tmp / "first"
        r = run("run", case, "--out", first, *args, "--stop-after", str(stop), mpi_ranks=ranks)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(json.loads((first / "summary.json").read_text())["flow"]["stopped_after_step"], stop)
        self.assertEqual(json.loads((first / "checkpoint/checkpoint.json").read_text())["step"], stop)
        second = self.tmp / "second"
        r = run("run", case, "--out", second, *args, "--restart", first, mpi_ranks=ranks)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn(f"restart from {first}: step {stop}", r.stdout)
        a = rows_without_timings(straight / "history.csv")
        b = rows_without_timings(second / "history.csv")
        self.assertEqual(len(a), steps + 1)
        for name in columns:
            self.assertIn(name, a[0])
        for k in range(len(a)):
            self.assertEqual(a[k], b[k], f"history row {k}")
        sa = json.loads((straight / "summary.json").read_text())["flow"]
        sb = json.loads((second / "summary.json").read_text())["flow"]
        for key in ("max_continuity_error", "max_orphans", "max_revived_cells", "min_clearance",
                    "bodies", "motion"):
            self.assertEqual(sa.get(key), sb.get(key), key)
        return sa

    def without_verification(self, case):
        """The case without its verification study (a comparison of two
        runs, which a checkpoint does not hold)."""
        text = case.read_text()
        copy = self.tmp / case.name
        copy.write_text(text[:text.index("verification:")])
        return copy

    def oscillating(self, ranks):
        flow = self.check(self.without_verification(OSCILLATING),
                          COARSE_OSCILLATING[1::2] + ["time.steps=30"], 30, 13, ranks,
                          columns=("revived_cells", "orphans"))
        self.assertGreater(flow["max_revived_cells"], 0)  # holes were uncovered on the way

    def test_a_grid_moving_over_a_background(self):
        self.oscillating(None)

    def test_a_grid_moving_over_a_background_on_two_ranks(self):
        self.oscillating(2)

    def sst_oscillating(self, ranks):
        # k-omega SST on the moving O-grid: k, omega and their old levels
        # are in the checkpoint; the wall distance is not, and follows from
        # the restored cells and where the wall is at the restart.
        flow = self.check(self.without_verification(OSCILLATING),
                          COARSE_OSCILLATING[1::2] + ["time.steps=16", SST], 16, 7, ranks,
                          columns=("residual_k", "residual_omega", "revived_cells"))
        self.assertGreater(flow["max_revived_cells"], 0)

    def test_sst_on_a_grid_moving_over_a_background(self):
        self.sst_oscillating(None)

    def test_sst_on_a_grid_moving_over_a_background_on_two_ranks(self):
        self.sst_oscillating(2)

    def test_sst_on_a_turning_grid_over_a_background(self):
        # The patch of freestream-moving turns: k and omega's gradient
        # weights turn with its cells, in the run and at the restart.
        flow = self.check(self.without_verification(FREESTREAM), ["time.steps=12", SST], 12, 5,
                          columns=("residual_k", "revived_cells"))
        self.assertNotEqual(flow["motion"]["yaw_deg"], 0.0)

    def test_sst_on_a_free_body_over_a_background(self):
        # The body's grids move at every corrector, so does its wall.
        case = self.tmp / "body.yaml"
        case.write_text(OVERSET_BODY)
        flow = self.check(case, ["time.steps=12", SST], 12, 5,
                          columns=("cylinder_z", "residual_k", "residual_omega"))
        self.assertLess(flow["bodies"][0]["position"][2], -0.01)  # it rose

    def free_body(self, ranks):
        case = self.tmp / "body.yaml"
        case.write_text(OVERSET_BODY)
        flow = self.check(case, [], 20, 9, ranks, columns=("cylinder_z", "cylinder_correctors"))
        self.assertLess(flow["bodies"][0]["position"][2], -0.05)  # it rose

    def test_a_free_body_over_a_background(self):
        self.free_body(None)

    def test_a_free_body_over_a_background_on_two_ranks(self):
        self.free_body(2)

    def test_a_held_body_released_after_the_restart_in_a_translating_frame(self):
        case = self.without_verification(LIGHT_BODY)
        sets = ["time.steps=16",
                "flow.frame={type: harmonic, amplitude: [0.2, 0.0, 0.1], frequency: 0.5}",
                "bodies.cylinder.motion={type: constant-velocity, velocity: [0, 0, 0]}",
                "bodies.cylinder.release_time=0.08"]
        flow = self.check(case, sets, 16, 5, columns=("cylinder_z",))
        self.assertLess(flow["bodies"][0]["position"][2], 0.0)  # released: it rose

    def test_a_propelled_body_whose_speed_order_comes_after_the_restart(self):
        # The light cylinder with a propeller, its commanded speed ordered
        # through the autopilot (reaction delay 0.03 s) at 0.06 s, and a
        # speed actuator that follows it slowly: the actuator's response and
        # the pending order cross the checkpoint at step 5. A pitch order the
        # body cannot follow (pitch is not free) winds up the pitch loop's
        # integral, so the stern-plane commands depend on the whole history.
        case = self.without_verification(LIGHT_BODY)
        sets = ["time.steps=14",
                "bodies.cylinder.subsystems={length: 1.0, propeller: {diameter: 0.1, "
                "thrust_coefficients: [0.5, -0.2], torque_coefficients: [0.0], "
                "self_propulsion_advance_ratio: 1.0}, actuators: {speed: {natural_frequency: 20, "
                "rate_limit: 5}}, commands: {initial: {speed: 0.2}}, autopilot: {reaction_delay: "
                "0.03, pitch: {proportional: 0.1, integral: 2.0}, "
                "orders: [{time: 0, pitch: 5}, {time: 0.06, speed: 0.6}]}}"]
        flow = self.check(case, sets, 14, 5, columns=("cylinder_commanded_speed",
                                                      "cylinder_X_propeller",
                                                      "cylinder_stern_planes_deg"))
        self.assertGreater(flow["bodies"][0]["velocity"][0], 0.0)  # pushed ahead
        rows = rows_without_timings(self.tmp / "straight" / "history.csv")
        speed = [float(r[rows[0].index("cylinder_commanded_speed")]) for r in rows[1:]]
        self.assertEqual(speed[7], 0.2)   # t = 0.08 s: the order is not due until 0.09 s
        self.assertGreater(speed[-1], 0.3)  # and was followed after the restart
        planes = [float(r[rows[0].index("cylinder_stern_planes_deg")]) for r in rows[1:]]
        self.assertLess(planes[-1], planes[6])  # the integral kept winding up (bow-up planes)

    def test_more_steps_on_two_ranks_with_a_prescribed_motion_are_refused(self):
        case = self.without_verification(OSCILLATING)
        args = [a for s in COARSE_OSCILLATING[1::2] + ["time.steps=4"] for a in ("--set", s)]
        r = run("run", case, "--out", self.tmp / "a", *args, mpi_ranks=2)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = run("run", case, "--out", self.tmp / "b", *args, "--set", "time.steps=8",
                "--restart", self.tmp / "a", mpi_ranks=2)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("its restart needs the time.steps it was started with", r.stderr)


if __name__ == "__main__":
    unittest.main()
