name: rising-s9
description: >
  Emergency rise S9 (seed Table 5.1) in fast mode: S8 with the stern planes
  set to hold a pitch of about 10 deg (-9 deg at 0 s, 0 at 16 s, 3 deg at
  40 s) instead of 20.
include: str-like-submarine.include.yaml
# yG0: the heel of the flooded boat at 3 m/s and zero incidence is, by 5.5,
# (K_P + yG W) / (BG B); the propeller alone gives -0.603 deg (S1's log), so
# -2 deg needs yG = (-0.034907 + 0.010528) BG = -0.006566 m for the whole
# boat (BG = 0.26933 m with full tanks), i.e. -0.007314 m for the dry part.
# The run's log prints the initial heel this gives.
submarine:
  ballast: {blow_start_time: 0}   # all four tanks blown at t = 0
  dry:
    centre_of_gravity: [-0.5125, -0.007314, 0.3]
hydrodynamics: coefficients
time: {dt: 0.05, steps: 1600}
initial:
  position: [0, 0, 100]
  roll: equilibrium
  velocity: [3, 0, 0, 0, 0, 0]
commands:
  initial: {speed: 3}
  stern_planes:
    - {time: 0, value: -9}
    - {time: 16, value: 0}
    - {time: 40, value: 3}
  speed:
    - {time: 0, value: 6}
manoeuvre: {type: rising, emergence_depth: 0}
