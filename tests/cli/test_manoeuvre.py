"""Fast mode through the command (issue 8): the emergency rises S1, S8 and S9
of the seed's Table 5.1 with the STR-like boat, checked against the seed's
qualitative findings (a roll instability before emergence, emergence roll
S9 > S8 > S1, S9 slower to rise than S8), second order in the time step,
the relaxed fixed point diverging at a large step where Newton does not,
the autopilot keeping a depth, the turning circle and the zig-zag, 1 and 2
ranks alike, and clear errors for bad fast-mode input."""
import csv
import json
import math
import pathlib
import shutil
import subprocess
import sys
import tempfile
import unittest

from test_cli import SOURCE, run

CASES = SOURCE / "cases/submarine"
# Seed ch. 5.3-5.4 (Watt's coefficient model and the URANS runs agree):
# emergence roll about 2, 10 and 18 degrees; instability at 41.8 s (S1, S8).
SEED_EMERGENCE_ROLL = {"s1": 2.0, "s8": 10.0, "s9": 18.0}


class ManoeuvreTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-manoeuvre-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def run_case(self, case, *sets, out=None, ranks=None, expect=0):
        out = out or self.tmp / (pathlib.Path(case).stem + "-" + str(len(list(self.tmp.iterdir()))))
        args = ["run", case, "--out", out]
        for s in sets:
            args += ["--set", s]
        r = run(*args, mpi_ranks=ranks)
        self.assertEqual(r.returncode, expect, r.stderr)
        summary = json.loads((out / "summary.json").read_text())
        return summary, out, r

    def test_rising_runs_reproduce_the_seeds_findings(self):
        m = {}
        for name in ("s1", "s8", "s9"):
            summary, out, _ = self.run_case(CASES / f"rising-{name}.yaml")
            m[name] = summary["manoeuvre"]
            f = m[name]
            print(f"{name}: surfaced at {f['time_to_surface_s']:.2f} s, emergence roll "
                  f"{f['emergence_roll_deg']:.2f} deg (seed ~{SEED_EMERGENCE_ROLL[name]:.0f}), "
                  f"unstable from {f['instability_time_s']:.2f} s (seed 41.8 s for S1, S8), "
                  f"peak pitch {f['max_abs_pitch_deg']:.1f} deg")
            self.assertTrue(f["surfaced"])
            # A roll instability (U_S < 0) sets in before the boat surfaces.
            self.assertIsNotNone(f["instability_time_s"])
            self.assertLess(f["instability_time_s"], f["time_to_surface_s"])
            self.assertLess(f["min_roll_stability_index"], 0)
            # The history carries U_S every step, and it changes sign there.
            with open(out / "history.csv") as h:
                rows = list(csv.DictReader(h))
            t = [float(r["time"]) for r in rows]
            us = [float(r["submarine_roll_stability_index_U_S"]) for r in rows]
            first_negative = next(i for i, v in enumerate(us) if v < 0)
            self.assertGreater(us[first_negative - 1], 0)
            self.assertLessEqual(t[first_negative - 1], f["instability_time_s"])
            self.assertGreaterEqual(t[first_negative], f["instability_time_s"])
            self.assertTrue((out / "vtk" / "trajectory.vtp").exists())
            if name == "s8":
                plot = subprocess.run([sys.executable, str(SOURCE / "post/plot_manoeuvre.py"), str(out)],
                                      capture_output=True, text=True, timeout=120)
                self.assertEqual(plot.returncode, 0, plot.stderr)
                for png in ("manoeuvre.png", "trajectory.png"):
                    self.assertGreater((out / "plots" / png).stat().st_size, 10000, png)
        roll = {k: abs(v["emergence_roll_deg"]) for k, v in m.items()}
        self.assertGreater(roll["s9"], roll["s8"])
        self.assertGreater(roll["s8"], roll["s1"])
        self.assertGreater(m["s9"]["time_to_surface_s"], m["s8"]["time_to_surface_s"])
        print(f"S9 rises {100 * (m['s9']['time_to_surface_s'] / m['s8']['time_to_surface_s'] - 1):.1f} % "
              "longer than S8 (seed 12 %)")

    def test_emergence_roll_is_second_order_in_the_time_step(self):
        rolls = []
        for dt, steps in ((0.1, 800), (0.05, 1600), (0.025, 3200)):
            summary, _, _ = self.run_case(CASES / "rising-s8.yaml", f"time.dt={dt}",
                                          f"time.steps={steps}")
            rolls.append(summary["manoeuvre"]["emergence_roll_deg"])
        order = math.log2(abs(rolls[0] - rolls[1]) / abs(rolls[1] - rolls[2]))
        print(f"S8 emergence roll at dt 0.1, 0.05, 0.025 s: {rolls}, observed order {order:.2f}")
        self.assertGreaterEqual(order, 1.8)
        # Four significant digits at the case's step.
        self.assertLess(abs(rolls[1] - rolls[2]), 5e-4 * abs(rolls[2]))

    def test_fixed_point_diverges_at_a_large_step_where_newton_converges(self):
        large = ["time.dt=2", "time.steps=30"]
        newton, _, _ = self.run_case(CASES / "rising-s1.yaml", *large)
        self.assertTrue(newton["manoeuvre"]["surfaced"])
        fixed_point = ["submarine.integrator.corrector=relaxed-fixed-point",
                       "submarine.integrator.max_correctors=10"]
        for gamma in (0.5, 0.25):
            s, _, _ = self.run_case(CASES / "rising-s1.yaml", *large, *fixed_point,
                                    f"submarine.integrator.relaxation={gamma}")
            self.assertTrue(s["manoeuvre"]["surfaced"], gamma)
        s, out, r = self.run_case(CASES / "rising-s1.yaml", *large, *fixed_point,
                                  "submarine.integrator.relaxation=0.75", expect=3)
        self.assertEqual(s["status"], "failed")
        self.assertIn("relaxed-fixed-point", r.stderr)
        # The steps before the failure are kept.
        with open(out / "history.csv") as h:
            self.assertGreater(len(list(csv.DictReader(h))), 2)

    def test_autopilot_keeps_an_ordered_depth(self):
        s, out, _ = self.run_case(CASES / "turning-circle.yaml", "commands.rudder=[]",
                                  "autopilot.orders=[{time: 0, depth: 80}]", "time.steps=6000")
        self.assertLess(abs(s["manoeuvre"]["final_depth_m"] - 80), 0.5)
        self.assertLess(abs(s["manoeuvre"]["final_pitch_deg"]), 0.5)

    def test_turning_circle_and_zig_zag_report_their_figures(self):
        s, _, _ = self.run_case(CASES / "turning-circle.yaml")
        c = s["manoeuvre"]["turning_circle"]
        print("turning circle:", json.dumps(c))
        self.assertGreater(c["heading_change_deg"], 720)
        for key in ("advance_m", "transfer_m", "tactical_diameter_m", "steady_turning_diameter_m"):
            self.assertGreater(c[key], 0, key)
        # A steady circle is a circle: its diameter near the tactical one.
        self.assertLess(abs(c["steady_turning_diameter_m"] / c["tactical_diameter_m"] - 1), 0.25)
        s, _, _ = self.run_case(CASES / "zig-zag-vertical.yaml")
        z = s["manoeuvre"]["zig_zag"]
        print("vertical zig-zag:", json.dumps(z))
        self.assertGreaterEqual(len(z["switch_times_s"]), 3)
        self.assertGreater(z["first_overshoot_deg"], 0)
        self.assertGreater(z["period_s"], 0)

    def test_two_ranks_give_the_one_rank_answer(self):
        one, _, _ = self.run_case(CASES / "rising-s9.yaml")
        two, _, _ = self.run_case(CASES / "rising-s9.yaml", ranks=2)
        for key in ("time_to_surface_s", "emergence_roll_deg", "instability_time_s"):
            self.assertEqual(one["manoeuvre"][key], two["manoeuvre"][key], key)

    def test_bad_input_names_file_line_and_key(self):
        case = (CASES / "rising-s1.yaml").read_text()
        def attempt(text, *sets, name="case.yaml"):
            path = self.tmp / name
            path.write_text(text)
            shutil.copy(CASES / "str-like-submarine.include.yaml", self.tmp)
            shutil.copy(CASES / "suboff-coefficients.csv", self.tmp)
            args = ["run", path, "--out", self.tmp / "bad"]
            for s in sets:
                args += ["--set", s]
            r = run(*args)
            self.assertEqual(r.returncode, 2, r.stderr)
            return r.stderr
        err = attempt(case, "submarine.coefficients.values.K_vv=1")
        self.assertIn("K_vv", err)
        self.assertIn("K_v", err)
        err = attempt(case.replace("str-like-submarine.include.yaml", "none.yaml"))
        self.assertIn("include: no file", err)
        self.assertIn("case.yaml:", err)
        err = attempt(case, "grids=[]")
        self.assertIn("solves no flow", err)
        err = attempt(case, "autopilot={orders: [{time: 10, pitch: 5}]}")
        self.assertIn("stern-plane schedule has a command at t = 38", err)
        err = attempt(case, "submarine.dry.mass=-1")
        self.assertIn("str-like-submarine.include.yaml", err.replace(str(self.tmp) + "/", ""))
        err = attempt(case, "submarine.coefficients.table=missing.csv")
        self.assertIn("missing.csv", err)


if __name__ == "__main__":
    unittest.main()
