"""Free bodies coupled to the flow through the command (issue 5): a light
body whose Newton corrector converges where the plain fixed point diverges,
a free body on an O-grid moving over a background giving the one-rank
answer on two ranks, and clear errors for inconsistent bodies."""
import json
import math
import pathlib
import shutil
import tempfile
import textwrap
import unittest

from test_cli import SOURCE, run, tight_linear_tolerances

LIGHT_BODY = SOURCE / "cases/verification/light-body.yaml"

# The light cylinder on an O-grid over a background, both turned into the
# x-z plane (z down): re-assembled at every corrector.
OVERSET_BODY = textwrap.dedent("""\
    name: light-body-overset
    grids:
      - name: background
        generator: {type: cartesian-box, min: [-6.0, -6.0, -0.05], max: [6.0, 4.0, 0.05],
                    cells: [60, 50, 1], two_d: true}
        transform: {roll_deg: 90}
        patches:
          x_min: {type: far-field}
          x_max: {type: far-field}
          y_min: {type: far-field}
          y_max: {type: far-field}
      - name: cylinder
        generator: {type: circle-o-grid, radius: 0.5, outer_radius: 1.5, n_around: 48,
                    first_cell_height: 0.03, growth_ratio: 1.15, thickness: 0.1}
        transform: {roll_deg: 90}
        patches:
          wall: {type: wall}
          outer: {type: overset}
    bodies:
      - name: cylinder
        grids: [cylinder]
        mass: 0.0392699
        inertia: [0.00249, 0.00491, 0.00249]
        volume: 0.0785398
        free: [surge, heave]
        integrator:
          added_mass: [0.0785398, 0.0, 0.0785398, 0.0, 0.0, 0.0]
          max_correctors: 4
    flow:
      kinematic_viscosity: 0.1
    time:
      mode: transient
      dt: 0.02
      steps: 20
    """)


class FreeBodyTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-bodies-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_newton_converges_where_the_plain_fixed_point_diverges(self):
        # Mass ratio 0.5, added mass twice the body's: appendix B's gain 2.
        out = self.tmp / "light"
        r = run("run", LIGHT_BODY, "--out", out, "--set", "time.steps=20")
        self.assertEqual(r.returncode, 0, r.stderr)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertTrue(flow["newton_converged"], flow)
        self.assertTrue(flow["fixed_point_diverged"], flow)
        self.assertAlmostEqual(flow["mass_ratio"], 0.5, delta=1e-6)
        body = flow["bodies"][0]
        self.assertLessEqual(body["correctors_per_step"], 3.0)
        # It rises (z down): buoyancy twice its weight, accelerating at about
        # g/3 at first, less once the flow's drag and history act on it.
        vz = body["velocity"][2]
        self.assertLess(vz, -0.3)
        self.assertGreater(vz, -9.80665 / 3 * 0.2)
        self.assertAlmostEqual(body["position"][0], 0.0, delta=1e-6)  # no side force
        self.assertEqual(body["velocity"][1], 0.0)  # sway is not free

    def test_a_free_body_over_a_background_gives_the_one_rank_answer(self):
        case = self.tmp / "overset.yaml"
        case.write_text(OVERSET_BODY)
        states = []
        for ranks in (None, 2):
            out = self.tmp / f"b{ranks}"
            r = run("run", case, "--out", out, *tight_linear_tolerances(), mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((out / "summary.json").read_text())["flow"]
            self.assertEqual(flow["max_orphans"], 0)
            body = flow["bodies"][0]
            states.append(body["position"] + body["velocity"])
            header = (out / "history.csv").read_text().splitlines()[0].split(",")
            for column in ("cylinder_z", "cylinder_vz", "cylinder_Z", "cylinder_correctors"):
                self.assertIn(column, header)
        self.assertLess(states[0][2], -0.05)  # it rose
        for a, b in zip(*states):
            self.assertAlmostEqual(a, b, delta=1e-9 * max(1.0, abs(a)))

    def test_a_propeller_pushes_a_cfd_body_and_enters_its_history(self):
        # The light cylinder with a propeller subsystem (seed 2.4: its thrust
        # adds to the flow's load): K_T = 0.5 at any J, D = 0.1 m, J_bs = 1,
        # u_c = 0.5 m/s, so n = 5 /s and the thrust is rho n^2 D^4 (1 - t)
        # K_T = 1.0828e-3 N at every speed. The body does not turn (surge and
        # heave only), so the same push given as external_force must move it
        # the same way; without either it does not surge at all.
        case = self.tmp / "light.yaml"
        text = LIGHT_BODY.read_text()
        case.write_text(text[:text.index("verification:")])
        thrust = 25 * 1e-4 * 0.8662 * 0.5
        propeller = ("bodies.cylinder.subsystems={length: 1.0, propeller: {diameter: 0.1, "
                     "thrust_coefficients: [0.5], torque_coefficients: [0.0], "
                     "self_propulsion_advance_ratio: 1.0}, commands: {initial: {speed: 0.5}}}")
        pushed = f"bodies.cylinder.external_force=[{thrust!r}, 0, 0]"
        states = {}
        for name, extra in (("bare", []), ("propelled", ["--set", propeller]),
                            ("pushed", ["--set", pushed])):
            out = self.tmp / name
            r = run("run", case, "--out", out, "--set", "time.steps=20", *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            body = json.loads((out / "summary.json").read_text())["flow"]["bodies"][0]
            states[name] = body["position"] + body["velocity"]
        self.assertAlmostEqual(states["bare"][3], 0.0, delta=1e-6)  # round-off of the O-grid
        # About 0.6 of thrust t / (m + m_added) = 1.84e-3 m/s after 0.2 s: the
        # viscous drag at this Reynolds number takes the rest.
        self.assertGreater(states["propelled"][3], 1e-3)
        for a, b in zip(states["propelled"], states["pushed"]):
            self.assertAlmostEqual(a, b, delta=1e-9 * max(1.0, abs(b)))
        rows = (self.tmp / "propelled" / "history.csv").read_text().splitlines()
        header = rows[0].split(",")
        last = rows[-1].split(",")
        self.assertAlmostEqual(float(last[header.index("cylinder_X_propeller")]), thrust,
                               delta=1e-9)
        self.assertEqual(float(last[header.index("cylinder_propeller_rps")]), 5.0)
        # (Its restart, bit for bit: test_restart.py.)

    def test_a_body_held_on_its_course_moves_freely_after_release(self):
        # Held at rest for 0.05 s, then free: it starts to rise only then.
        out = self.tmp / "held"
        r = run("run", LIGHT_BODY, "--out", out, "--set", "time.steps=10",
                "--set", "bodies.cylinder.motion={type: constant-velocity, velocity: [0, 0, 0]}",
                "--set", "bodies.cylinder.release_time=0.05")
        self.assertEqual(r.returncode, 0, r.stderr)
        rows = (out / "history.csv").read_text().splitlines()
        header = rows[0].split(",")
        z = [float(row.split(",")[header.index("cylinder_z")]) for row in rows[1:]]
        self.assertEqual(z[:5], [0.0] * 5)  # t = 0.01 ... 0.05 s: held
        self.assertTrue(all(a > b for a, b in zip(z[4:], z[5:])), z)  # rising (z down)
        r = run("run", LIGHT_BODY, "--out", self.tmp / "nomotion",
                "--set", "bodies.cylinder.release_time=0.05")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("give it motion:", r.stderr)

    def test_the_same_free_body_in_a_translating_frame_follows_the_same_path(self):
        # The light cylinder solved in the inertial frame and in a frame
        # oscillating by (0.2, 0, 0.1) m at 0.5 Hz (up to 2 m/s^2): its
        # grid then moves with the body less the frame, the fluid gets the
        # apparent force. The inertial trajectories must agree (z 7e-6 m
        # apart after 0.3 s when this was written, of 0.091 m risen).
        case = self.tmp / "light.yaml"
        text = LIGHT_BODY.read_text()
        case.write_text(text[:text.index("verification:")])
        bodies = []
        for name, extra in (("inertial", []),
                            ("frame", ["--set", "flow.frame={type: harmonic, "
                                       "amplitude: [0.2, 0.0, 0.1], frequency: 0.5}"])):
            out = self.tmp / name
            r = run("run", case, "--out", out, "--set", "time.steps=30", *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            bodies.append(json.loads((out / "summary.json").read_text())["flow"]["bodies"][0])
        inertial, frame = bodies
        rise = abs(inertial["position"][2])
        self.assertGreater(rise, 0.05)
        self.assertLess(abs(frame["position"][2] - inertial["position"][2]), 1e-3 * rise)
        self.assertLess(abs(frame["position"][0] - inertial["position"][0]), 1e-2 * rise)
        self.assertLess(abs(frame["velocity"][2] - inertial["velocity"][2]),
                        1e-3 * abs(inertial["velocity"][2]))

    def test_a_body_without_mass_and_inertia_is_a_uniform_solid_of_its_surface(self):
        # The light cylinder with no mass:, inertia: or volume: is a uniform
        # solid of the fluid's density (2 kg/m^3 here) filling its body
        # surface, a 64-gon prism (R = 0.5 m, L = 0.1 m along inertial y
        # after the roll): V = n/2 R^2 sin(a) L with a = 2 pi/n, axial moment
        # rho L J with J = n R^4 sin(a) (2 + cos a)/12 (the polygon's polar
        # moment), transverse rho L J/2 + m L^2/12, all about its centre, the
        # body origin. Neutrally buoyant, it stays where it is.
        text = LIGHT_BODY.read_text()
        text = text[:text.index("verification:")]
        for key in ("mass: 0.0392699", "inertia: [0.00249, 0.00491, 0.00249]",
                    "volume: 0.0785398"):
            self.assertIn(key, text)
            text = text.replace(key, "")
        case = self.tmp / "solid.yaml"
        case.write_text(text)
        out = self.tmp / "solid"
        r = run("run", case, "--out", out, "--set", "time.steps=2", "--set", "flow.density=2.0")
        self.assertEqual(r.returncode, 0, r.stderr)
        n, radius, length, rho = 64, 0.5, 0.1, 2.0
        a = 2 * math.pi / n
        volume = n / 2 * radius**2 * math.sin(a) * length
        mass = rho * volume
        polar = n * radius**4 * math.sin(a) * (2 + math.cos(a)) / 12
        axial = rho * length * polar
        transverse = rho * length * polar / 2 + mass * length**2 / 12
        body = json.loads((out / "summary.json").read_text())["flow"]["bodies"][0]
        m = body["mass_properties"]
        self.assertAlmostEqual(m["mass"], mass, delta=1e-12 * mass)
        self.assertAlmostEqual(m["volume"], volume, delta=1e-12 * volume)
        for k in range(3):
            self.assertAlmostEqual(m["centre_of_gravity"][k], 0.0, delta=1e-15)
            self.assertAlmostEqual(m["centre_of_buoyancy"][k], 0.0, delta=1e-15)
        expected = [[transverse, 0, 0], [0, axial, 0], [0, 0, transverse]]
        for i in range(3):
            for j in range(3):
                self.assertAlmostEqual(m["inertia"][i][j], expected[i][j], delta=1e-12 * axial,
                                       msg=(i, j))
        log = (out / "log.txt").read_text()
        self.assertIn("body 'cylinder': a uniform solid of 2 kg/m^3 filling the body surface "
                      "of grid cylinder", log)
        self.assertIn(f"body 'cylinder': mass {mass:.6g} kg", log)
        self.assertLess(abs(body["velocity"][2]), 1e-6)  # weight = buoyancy
        # One of mass: and inertia: alone is refused, naming the key.
        case.write_text(text.replace("    grids: [cylinder]",
                                     "    grids: [cylinder]\n    mass: 1.0"))
        r = run("run", case, "--out", self.tmp / "half")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("solid.yaml", r.stderr)
        self.assertIn("give both mass: and inertia:, or neither", r.stderr)

    def test_inconsistent_bodies_are_refused_before_the_first_step(self):
        text = LIGHT_BODY.read_text()
        cases = {
            "mass: 0.0392699": ("mass: -1.0", "mass"),
            "inertia: [0.00249, 0.00491, 0.00249]": ("inertia: [0.001, 0.01, 0.001]", "inertia"),
            "grids: [cylinder]": ("grids: [hull]", "no grid 'hull'"),
            "free: [surge, heave]": ("free: [surge, hover]", "unknown degree of freedom 'hover'"),
        }
        for old, (new, message) in cases.items():
            case = self.tmp / "bad.yaml"
            case.write_text(text.replace(old, new))
            r = run("run", case, "--out", self.tmp / "bad")
            self.assertEqual(r.returncode, 2, (new, r.stderr))
            self.assertIn(message, r.stderr)
            self.assertIn("bad.yaml", r.stderr)
        # A body whose grid has no wall takes no load from the flow.
        case = self.tmp / "nowall.yaml"
        case.write_text(text.replace("wall: {type: wall}", "wall: {type: slip}"))
        r = run("run", case, "--out", self.tmp / "nw")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("no wall patch", r.stderr)
        # A grid with a motion of its own cannot also move with a body.
        case = self.tmp / "both.yaml"
        case.write_text(text.replace("      outer: {type: far-field}\n",
                                     "      outer: {type: far-field}\n"
                                     "    motion: {type: constant-velocity, velocity: [1, 0, 0]}\n"))
        r = run("run", case, "--out", self.tmp / "both")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("has a motion: of its own", r.stderr)


if __name__ == "__main__":
    unittest.main()
