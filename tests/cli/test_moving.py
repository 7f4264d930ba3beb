"""Moving grids through the command (issue 5): a uniform stream kept to
round-off on an oscillating, turning grid, alone and over a background
(overset, re-assembled every step), on 1 and 2 ranks; a vortex that stays
where the fluid puts it while the grid slides under it; Dutsch's
oscillating cylinder against its translating frame, on one grid and on an
O-grid moving over a background, whose answer does not depend on the
number of ranks; and clear errors for what moving grids do not do yet."""
import json
import pathlib
import shutil
import tempfile
import textwrap
import unittest

from test_cli import SOURCE, run, tight_linear_tolerances

FREESTREAM = SOURCE / "cases/verification/freestream-moving.yaml"
FREESTREAM_ONE_GRID = SOURCE / "cases/verification/freestream-moving-one-grid.yaml"
OSCILLATING = SOURCE / "cases/verification/oscillating-cylinder.yaml"
# The overset oscillating cylinder coarse (0.2 m cells where the grids
# meet) and for one period: 4 300 cells, a few seconds.
COARSE_OSCILLATING = [
    "--set", "grids.background.generator.cells=[60,52,1]",
    "--set", "grids.background.generator.stretching.x.core_cells=40",
    "--set", "grids.background.generator.stretching.y.core_cells=30",
    "--set", "grids.cylinder.generator.n_around=64",
    "--set", "grids.cylinder.generator.first_cell_height=0.02",
    "--set", "grids.cylinder.generator.growth_ratio=1.15",
    "--set", "time.dt=0.04", "--set", "time.steps=125"]

# A Lamb-Oseen vortex carried by a slow stream (0.2 m/s) through a square
# grid; `motion` is added below to slide the grid under it.
VORTEX_CASE = textwrap.dedent("""\
    name: vortex-under-a-moving-grid
    grids:
      - name: box
        generator:
          type: cartesian-box
          min: [-2.0, -2.0, -0.05]
          max: [2.0, 2.0, 0.05]
          cells: [40, 40, 1]
          two_d: true
    {motion}
    flow:
      kinematic_viscosity: 0.001
      free_stream: [0.2, 0.0, 0.0]
      initial_velocity: [0.2, 0.0, 0.0]
      initial_vortex: {{centre: [-0.4, 0.0, 0.0], circulation: 1.0, core_radius: 0.3}}
    time:
      mode: transient
      dt: 0.05
      steps: 40
    """)


def vortex_centre(vtu):
    """Pressure-weighted centroid of the cells below 60 % of the minimum
    kinematic pressure: the vortex core, to a fraction of a cell."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = (vtk.vtkXMLPUnstructuredGridReader() if str(vtu).endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(str(vtu))
    reader.Update()
    data = reader.GetOutput()
    centres = vtk.vtkCellCenters()
    centres.SetInputData(data)
    centres.Update()
    x = vtk_to_numpy(centres.GetOutput().GetPoints().GetData())
    p = vtk_to_numpy(data.GetCellData().GetArray("kinematic_pressure"))
    core = p < 0.6 * p.min()
    w = p[core] - 0.6 * p.min()
    return (x[core] * w[:, None]).sum(axis=0) / w.sum()


class MovingGridTest(unittest.TestCase):
    def setUp(self):
        self.tmp = pathlib.Path(tempfile.mkdtemp(prefix="oversea-moving-"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_uniform_stream_stays_uniform_on_1_and_2_ranks(self):
        deviations = []
        for ranks in (None, 2):
            out = self.tmp / f"r{ranks}"
            r = run("run", FREESTREAM_ONE_GRID, "--out", out, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((out / "summary.json").read_text())["flow"]
            deviations.append(flow["max_velocity_deviation"])
            # The grid did move: at t = 2 s the harmonic motion (f = 0.5 Hz,
            # rotation phase 60 deg) has it turned by 20 sin(2 pi + 60 deg) deg.
            motion = flow["motion"]
            self.assertAlmostEqual(motion["yaw_deg"], 20 * 3 ** 0.5 / 2, delta=1e-9)
        for d in deviations:
            self.assertLess(d, 1e-12)

    def test_uniform_stream_stays_uniform_on_moving_overset_grids(self):
        # The patch oscillates and turns over the background, re-assembled
        # every step: cells it uncovers take their donors' values, so the
        # stream stays exact everywhere (2.4e-15 when this was written).
        for ranks in (None, 2):
            out = self.tmp / f"o{ranks}"
            r = run("run", FREESTREAM, "--out", out, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((out / "summary.json").read_text())["flow"]
            self.assertLess(flow["max_velocity_deviation"], 1e-12, ranks)
            self.assertEqual(flow["max_orphans"], 0)
            self.assertGreater(flow["max_revived_cells"], 0)  # holes the patch left
            # At t = 4 s (f = 0.25 Hz, rotation phase 60 deg): 30 sin(2 pi + 60 deg) deg.
            self.assertEqual(flow["motion"]["grid"], "patch")
            self.assertAlmostEqual(flow["motion"]["yaw_deg"], 30 * 3 ** 0.5 / 2, delta=1e-9)
            header = (out / "history.csv").read_text().splitlines()[0].split(",")
            for column in ("orphans", "receptors", "revived_cells", "assembly_s"):
                self.assertIn(column, header)

    def test_sst_keeps_a_uniform_stream_and_uniform_turbulence_on_moving_grids(self):
        # k-omega SST on the same moving grids (no wall: F1 = F2 = 0, the
        # k-epsilon branch). The stream carries decaying free-stream
        # turbulence, so nu_t varies, and the velocity must stay uniform
        # all the same (through nu_t's faces, the receptor rows of k and
        # omega and the revived cells).
        from test_turbulence import cell_arrays  # (it imports this module)
        # Steps of 0.2 s, in which the patch moves up to 1.3 cells of the
        # background's: cells it uncovers go from hole to field at once.
        sst = ["--set", "turbulence={model: sst, k: 1.0e-4, omega: 1.0}", "--set", "time.dt=0.2",
               "--set", "time.steps=10"]
        out = self.tmp / "stream"
        r = run("run", FREESTREAM, "--out", out, *sst)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("no wall patch", r.stdout)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertLess(flow["max_velocity_deviation"], 1e-12)
        self.assertGreater(flow["max_revived_cells"], 0)
        # In fluid at rest nothing enters from the far field: k and omega
        # decay alike in every cell (dk/dt = -beta* omega k, domega/dt =
        # -beta2 omega^2), so they must stay uniform to round-off while the
        # patch moves, cells it uncovers take their donors' k and omega at
        # every time level, and the mesh-motion fluxes close on every cell.
        # Revived cells that kept the values they had when they were
        # covered put 3 % into the field.
        case = self.tmp / "rest.yaml"
        text = FREESTREAM.read_text()
        case.write_text(text[:text.index("verification:")])
        out = self.tmp / "rest"
        r = run("run", case, "--out", out, *sst, "--set", "flow.free_stream=[0, 0, 0]",
                "--set", "flow.initial_velocity=[0, 0, 0]", "--set", "output.interval=10",
                *tight_linear_tolerances())
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertGreater(json.loads((out / "summary.json").read_text())["flow"]["max_revived_cells"], 0)
        arrays = cell_arrays(out / "vtk/overset_10.vtu", ("k", "omega", "iblank"))
        spread, values = {}, {}
        for name in ("k", "omega"):
            values[name] = [v for v, i in zip(arrays[name], arrays["iblank"]) if i != 0]
            spread[name] = (max(values[name]) - min(values[name])) / max(values[name])
            self.assertLess(spread[name], 1e-12, name)
        # It did decay: by (1 + 0.0828 t)^(-0.09/0.0828) = 0.85 at t = 2 s.
        self.assertAlmostEqual(max(values["k"]) / 1e-4, 0.846, delta=0.01)
        print(f"uniform k, omega on moving grids: relative spread k {spread['k']:.1e}, "
              f"omega {spread['omega']:.1e}; stream |u - U|/|U| {flow['max_velocity_deviation']:.1e}")

    def test_a_vortex_is_not_dragged_along_by_the_grid(self):
        # The same vortex on a fixed grid and on one sliding at 0.5 m/s (1 m,
        # 10 cells, by the end): the mesh-motion fluxes take the grid's motion
        # out of the convection, so the core ends where the stream took it.
        centres = []
        for name, motion in (("fixed", ""),
                             ("sliding", "    motion: {type: constant-velocity, velocity: [0.5, 0.0, 0.0]}")):
            case = self.tmp / f"{name}.yaml"
            case.write_text(VORTEX_CASE.format(motion=motion))
            out = self.tmp / name
            r = run("run", case, "--out", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            centres.append(vortex_centre(out / "vtk" / "box_40.vtu"))
        fixed, sliding = centres
        # The sliding grid on two ranks: each moves its own part.
        out = self.tmp / "sliding2"
        r = run("run", self.tmp / "sliding.yaml", "--out", out, mpi_ranks=2)
        self.assertEqual(r.returncode, 0, r.stderr)
        two = vortex_centre(out / "vtk" / "box_40.pvtu")
        self.assertLess(abs(two - sliding).max(), 1e-6, (sliding, two))
        h = 0.1
        self.assertLess(abs(fixed[0] - 0.0), 0.5 * h, fixed)  # −0.4 + 0.2 × 2 s
        # Convected through cells at other places, the core lands within half
        # a cell of the fixed grid's (0.036 m apart when this was written);
        # without the mesh-motion fluxes it is dragged the full 1 m.
        self.assertLess(abs(sliding[0] - fixed[0]), 0.5 * h, (fixed, sliding))
        self.assertLess(abs(sliding[1] - fixed[1]), 0.5 * h, (fixed, sliding))

    def test_oscillating_cylinder_matches_its_translating_frame(self):
        # Dutsch's cylinder (Re 100, KC 5), coarse, one period: the O-grid
        # moving through still fluid, and fixed in the frame that moves with
        # it. Their wall forces must agree to the 2 % of the force
        # amplitude (1.3e-4 when this was written; 0.11 without the frame's
        # apparent force, so the comparison does see the physics).
        out = self.tmp / "osc"
        r = run("run", SOURCE / "cases/verification/oscillating-cylinder-one-grid.yaml", "--out", out,
                "--set", "grids.cylinder.generator.n_around=48", "--set", "time.steps=125",
                "--set", "time.dt=0.04", "--set", "verification.analysis_start=0")
        self.assertEqual(r.returncode, 0, r.stderr)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertLessEqual(flow["force_rms_error"], 0.02, flow)
        self.assertTrue((out / "frame" / "history.csv").exists())
        self.assertAlmostEqual(flow["motion"]["position"][0], 0.0, delta=1e-9)  # x(5 s) = -A sin 2 pi

    def test_oscillating_cylinder_over_a_background_matches_its_translating_frame(self):
        # The setup, coarse, one period: the O-grid moves over the
        # fixed background, re-assembled every step; the frame run fixes
        # both grids in the frame moving with the cylinder (0.0021 of the
        # force amplitude when this was written; the issue asks <= 0.02).
        out = self.tmp / "osc"
        r = run("run", OSCILLATING, "--out", out, *COARSE_OSCILLATING,
                "--set", "verification.analysis_start=0")
        self.assertEqual(r.returncode, 0, r.stderr)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertLessEqual(flow["force_rms_error"], 0.02, flow)
        self.assertEqual(flow["max_orphans"], 0)
        self.assertLess(flow["max_continuity_error"], 1e-6)
        self.assertTrue((out / "frame" / "history.csv").exists())

    def test_moving_overset_grids_give_the_one_rank_answer(self):
        # 2 ranks keep their t = 0 cells while the O-grid moves across the
        # partition; the ghosts found from the motion hold every donor. With
        # tight linear tolerances the two agree to round-off.
        case = self.tmp / "moving.yaml"
        text = OSCILLATING.read_text()
        case.write_text(text[:text.index("verification:")])
        tight = tight_linear_tolerances()
        results = []
        for ranks in (None, 2):
            out = self.tmp / f"m{ranks}"
            r = run("run", case, "--out", out, *COARSE_OSCILLATING, "--set", "time.steps=40",
                    *tight, mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            flow = json.loads((out / "summary.json").read_text())["flow"]
            results.append([flow[f"final_residual_{k}"] for k in "uvp"])
        for a, b in zip(*results):
            self.assertAlmostEqual(a, b, delta=1e-8 * abs(a))

    def test_two_bodies_pass_with_no_orphans_and_mass_kept(self):
        # The ship starts 3.5 m nearer, so the two pass at t = 3 s; at
        # dt = 0.04 s the run is 100 steps and the O-grids overlap from
        # t = 2 s to 4 s. Every step the three grids are assembled again.
        out = self.tmp / "two"
        r = run("run", SOURCE / "cases/verification/two-body-passing.yaml", "--out", out,
                "--set", "grids.ship.transform.translation=[-1.5, 1.0, 0.0]",
                "--set", "time.dt=0.04", "--set", "time.steps=100")
        self.assertEqual(r.returncode, 0, r.stderr)
        flow = json.loads((out / "summary.json").read_text())["flow"]
        self.assertEqual(flow["max_orphans"], 0)
        self.assertLess(flow["max_continuity_error"], 1e-6)
        self.assertGreater(flow["max_revived_cells"], 0)
        rows = (out / "history.csv").read_text().splitlines()
        header = rows[0].split(",")
        col = header.index("force_pressure_y_submarine/wall")
        fy = [float(row.split(",")[col]) for row in rows[1:]]
        # Passing under the ship the submarine is first pushed down, then
        # drawn up (the sign change of the interaction force).
        self.assertLess(min(fy[40:75]), 0.0)
        self.assertGreater(max(fy[75:]), 0.0)
        # FCL's clearance: hull bottom at y = 0.5 m, submarine top at
        # -0.55 m, less the facets' sagitta.
        (pair,) = flow["min_clearance"]
        self.assertEqual(pair["bodies"], ["ship", "submarine"])
        self.assertAlmostEqual(pair["clearance"], 1.05, delta=0.01)
        self.assertAlmostEqual(pair["time"], 3.0, delta=0.05)
        self.assertIn("clearance_ship|submarine", header)

    def test_the_fringe_mass_correction_balances_each_grid_on_one_and_two_ranks(self):
        # The ship's grid overlaps the background's from the start: with
        # solver.overset_mass_correction the fluxes each pressure solve starts
        # from are balanced on every grid, and the fringe imbalance after the
        # solve (history.csv's largest over the grids) falls to about a third
        # over the first 30 steps (0.0026 against 0.009 as measured); two
        # ranks give the one-rank answer.
        case = SOURCE / "cases/verification/two-body-passing.yaml"
        common = ("--set", "time.dt=0.04", "--set", "output.vtk=false")
        on = ("--set", "solver.overset_mass_correction=true")

        def imbalances(out):
            rows = (out / "history.csv").read_text().splitlines()
            col = rows[0].split(",").index("fringe_imbalance")
            return [float(row.split(",")[col]) for row in rows[1:]]

        def mean(values):
            return sum(values) / len(values)

        series = {}
        for name, extra in (("off", ()), ("on", on)):
            out = self.tmp / name
            r = run("run", case, "--out", out, *common, "--set", "time.steps=30", *extra)
            self.assertEqual(r.returncode, 0, r.stderr)
            series[name] = imbalances(out)[5:]
        self.assertLess(mean(series["on"]), 0.5 * mean(series["off"]))

        tight = ("--set", "solver.pressure.relative_tolerance=1e-10",
                 "--set", "solver.pressure.intermediate_relative_tolerance=1e-10",
                 "--set", "solver.momentum.relative_tolerance=1e-10")
        parts = []
        for ranks in (None, 2):
            out = self.tmp / f"ranks{ranks}"
            r = run("run", case, "--out", out, *common, "--set", "time.steps=8", *on, *tight,
                    mpi_ranks=ranks)
            self.assertEqual(r.returncode, 0, r.stderr)
            parts.append(imbalances(out))
        for a, b in zip(*parts):
            self.assertAlmostEqual(a, b, delta=1e-6 * max(parts[0]))

    def test_a_wider_overlap_smooths_a_moving_bodys_pressure_force(self):
        # The ship of two-body-passing alone, moving over the background:
        # its pressure drag jumps at the steps the background's fringe moves.
        # With a margin of 0.25 each grid keeps its field cells until the
        # other's are four times smaller, and the step-to-step
        # second difference of the drag after step 50 has 0.45 times the RMS
        # it has with the minimal overlap (0.999), as measured (0.0068
        # against 0.0152); the mean drag moves by 0.8 %.
        text = (SOURCE / "cases/verification/two-body-passing.yaml").read_text()
        start, end = text.index("  - name: submarine"), text.index("\nflow:") + 1
        case = self.tmp / "ship-alone.yaml"
        case.write_text(text[:start] + text[end:])

        def drag(margin):
            out = self.tmp / f"margin{margin}"
            r = run("run", case, "--out", out, "--set", "output.vtk=false",
                    "--set", "time.steps=150",
                    "--set", f"assembly.volume_ratio_margin={margin}")
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = (out / "history.csv").read_text().splitlines()
            col = rows[0].split(",").index("force_pressure_x_ship/wall")
            return [float(row.split(",")[col]) for row in rows[1:]][50:]

        def rms_second_difference(f):
            d2 = [f[i + 1] - 2 * f[i] + f[i - 1] for i in range(1, len(f) - 1)]
            return (sum(x * x for x in d2) / len(d2)) ** 0.5

        wide, minimal = drag(0.25), drag(0.999)
        self.assertLess(rms_second_difference(wide), 0.6 * rms_second_difference(minimal))
        mean_wide, mean_minimal = sum(wide) / len(wide), sum(minimal) / len(minimal)
        self.assertAlmostEqual(mean_wide, mean_minimal, delta=0.02 * abs(mean_minimal))

    def test_bodies_in_contact_stop_the_run_or_are_refused(self):
        case = SOURCE / "cases/verification/two-body-passing.yaml"
        # On a collision course, stopped at 0.1 m with exit status 4.
        out = self.tmp / "collide"
        r = run("run", case, "--out", out,
                "--set", "grids.submarine.transform.translation=[3.0, 0.3, 0.0]",
                "--set", "time.dt=0.04", "--set", "time.steps=200",
                "--set", "assembly.contact_clearance=0.1")
        self.assertEqual(r.returncode, 4, r.stderr)
        self.assertIn("bodies 'ship' and 'submarine' are in contact at t = 4.92", r.stderr)
        self.assertTrue((out / "vtk" / "overset_contact_flow.pvd").exists())
        self.assertEqual(json.loads((out / "summary.json").read_text())["exit_status"], 4)
        # Overlapping at the start: refused before anything is assembled.
        r = run("run", case, "--out", self.tmp / "overlap",
                "--set", "grids.submarine.transform.translation=[-4.5, 0.5, 0.0]")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("start in contact", r.stderr)

    def test_what_moving_grids_do_not_do_yet_is_refused(self):
        r = run("run", OSCILLATING, "--out", self.tmp / "o", *COARSE_OSCILLATING,
                "--set", "grids.background.motion={type: harmonic, frequency: 1.0, amplitude: [0.1, 0, 0]}")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("needs exactly one grid with a motion", r.stderr)
        steady = self.tmp / "steady.yaml"
        steady.write_text(VORTEX_CASE.format(
            motion="    motion: {type: constant-velocity, velocity: [0.5, 0.0, 0.0]}").replace(
            "mode: transient\n  dt: 0.05\n  steps: 40", "mode: steady\n  steps: 5"))
        r = run("run", steady, "--out", self.tmp / "s")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("time.mode transient", r.stderr)
        r = run("run", SOURCE / "cases/verification/mms-steady.yaml", "--out", self.tmp / "m",
                "--set", "grids.box.motion={type: constant-velocity, velocity: [0.1, 0, 0]}")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("study solves fixed grids", r.stderr)
        profiled = self.tmp / "profiled.yaml"
        profiled.write_text(VORTEX_CASE.format(motion=textwrap.indent(textwrap.dedent("""\
            patches:
              x_min:
                type: inlet
                velocity: [0.3, 0.0, 0.0]
                profile: {type: parabolic, from: [-2.0, -2.0, 0.0], to: [-2.0, 2.0, 0.0]}
            motion: {type: constant-velocity, velocity: [0.5, 0.0, 0.0]}"""), "    ")))
        r = run("run", profiled, "--out", self.tmp / "p")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("inlet profile is a function of position", r.stderr)
        r = run("run", FREESTREAM_ONE_GRID, "--out", self.tmp / "c", "--set", "verification.type=frame-comparison")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("rotates, and a frame only translates", r.stderr)
        r = run("run", FREESTREAM_ONE_GRID, "--out", self.tmp / "r",
                "--set", "flow.frame={type: harmonic, frequency: 1.0, rotation_amplitude_deg: 5}")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("a frame of reference only translates", r.stderr)
        r = run("run", FREESTREAM_ONE_GRID, "--out", self.tmp / "f", "--set", "grids.box.motion.frequency=0")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("frequency", r.stderr)


if __name__ == "__main__":
    unittest.main()
