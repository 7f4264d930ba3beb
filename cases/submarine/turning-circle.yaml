name: turning-circle
description: >
  Turning circle in fast mode at 6 m/s and 100 m: rudder 25 deg from t = 10 s
  and held, depth kept by the autopilot through the stern planes; 250 s
  (about three turns), for the advance, transfer, tactical and steady
  turning diameters.
include: str-like-submarine.include.yaml
hydrodynamics: coefficients
time: {dt: 0.05, steps: 5000}
initial:
  position: [0, 0, 100]
  roll: equilibrium
  velocity: [6, 0, 0, 0, 0, 0]
commands:
  initial: {speed: 6}
  rudder:
    - {time: 10, value: 25}
autopilot:
  # Depth error [m] to a pitch command [deg]; pitch error [rad] to stern
  # planes [rad]. Chosen on this boat: a 10 deg pitch order settles without
  # overshoot in about 30 s (P 4, D 30 s; the planes' 5 deg/s rate limit and
  # the slow pitch response make the unit test's gains oscillate), and a
  # 20 m depth change settles in about 300 s.
  depth: {proportional: 0.5, integral: 0.0, derivative: 10}
  pitch: {proportional: 4.0, integral: 0.1, derivative: 30}
  max_pitch_command: 10
  stern_plane_limit: 25
  orders:
    - {time: 0, depth: 100}
manoeuvre: {type: turning-circle}
