# Cost of a coupled moving 3-D overset step (issue 5, bench/moving): a free
# sphere (D = 1 m, twice as dense as the water) on its cubed-sphere O-grid,
# launched at 1 m/s through still water (Re 100) over a Cartesian
# background and coasting in surge, about 0.6 M cells in all. Every step
# the body is predicted and corrected (at least twice, Newton with the
# sphere's added mass), and at each the O-grid moves, the two grids are
# assembled again and the systems are rebuilt; summary.json flow.step_cost
# splits the step into flow, assembly, grid motion and body parts (the
# issue's goal: assembly <= 10 % of a step). bench/moving/run.py runs it
# and reports the split.
name: moving-sphere
description: sphere moving through still water on an overset O-grid, 0.6 M cells
grids:
  - name: background
    generator:
      type: cartesian-box
      min: [-12.0, -10.0, -10.0]
      max: [12.0, 10.0, 10.0]
      cells: [80, 70, 70]
      stretching:
        x: {kind: core, from: -4.0, to: 3.0, core_cells: 52}
        y: {kind: core, from: -3.0, to: 3.0, core_cells: 44}
        z: {kind: core, from: -3.0, to: 3.0, core_cells: 44}
    patches:
      x_min: {type: far-field}
      x_max: {type: far-field}
      y_min: {type: far-field}
      y_max: {type: far-field}
      z_min: {type: far-field}
      z_max: {type: far-field}
  - name: sphere
    generator:
      type: sphere-o-grid
      radius: 0.5
      outer_radius: 2.5
      n_per_edge: 32
      first_cell_height: 0.006
      growth_ratio: 1.12
    patches:
      wall: {type: wall}
      outer: {type: overset}
bodies:
  - name: sphere
    grids: [sphere]
    mass: 1.047198
    inertia: [0.1047198, 0.1047198, 0.1047198]
    volume: 0.5235988
    gravity: 0.0
    velocity: [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    free: [surge]
    integrator:
      corrector: newton
      added_mass: [0.2617994, 0.2617994, 0.2617994, 0.0, 0.0, 0.0]
flow:
  kinematic_viscosity: 0.01
time:
  mode: transient
  scheme: bdf2
  dt: 0.02
  steps: 5
output:
  vtk: false
