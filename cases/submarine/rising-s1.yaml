name: rising-s1
description: >
  Emergency rise S1 (seed Table 5.1) in fast mode: from 100 m at 3 m/s,
  level; at t = 0 all four main ballast tanks are blown, the stern planes go
  to -20 deg (then -1 deg at 17 s, 3 deg at 38 s) and the commanded speed to
  6 m/s. The initial heel is the propeller torque's equilibrium (seed 5.5).
include: str-like-submarine.include.yaml
hydrodynamics: coefficients
submarine:
  ballast: {blow_start_time: 0}   # all four tanks blown at t = 0
time: {dt: 0.05, steps: 1600}
initial:
  position: [0, 0, 100]
  roll: equilibrium
  velocity: [3, 0, 0, 0, 0, 0]
commands:
  initial: {speed: 3}
  stern_planes:
    - {time: 0, value: -20}
    - {time: 17, value: -1}
    - {time: 38, value: 3}
  speed:
    - {time: 0, value: 6}
manoeuvre: {type: rising, emergence_depth: 0}
