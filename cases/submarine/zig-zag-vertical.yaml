name: zig-zag-vertical
description: >
  Vertical 10/10 zig-zag in fast mode at 6 m/s from 100 m: from t = 5 s the
  stern planes go to -10 deg (bow up) until the pitch reaches +10 deg, then
  to +10 deg until it reaches -10 deg, and so on; the overshoots and period.
include: str-like-submarine.include.yaml
hydrodynamics: coefficients
time: {dt: 0.05, steps: 6000}
initial:
  position: [0, 0, 100]
  roll: equilibrium
  velocity: [6, 0, 0, 0, 0, 0]
commands:
  initial: {speed: 6}
zig_zag: {plane: vertical, deflection: 10, switch_angle: 10, start_time: 5}
manoeuvre: {type: zig-zag}
