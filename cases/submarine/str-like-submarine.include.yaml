# The STR-like submarine of the seed's rising runs (PHYSICS.md: L = 70 m,
# L/D = 8.75, 3000 t, four main ballast tanks), for the fast mode: the
# coefficient model is DARPA SUBOFF's (Roddy 1990, suboff-coefficients.csv,
# a copy of shared/reference/suboff_coefficients.csv) in the prime system,
# which carries over to 70 m unchanged. Where SUBOFF has no public value the
# number is an ESTIMATE and says so. Included by the cases of this folder
# (`include: str-like-submarine.include.yaml`); a case overrides any key.
submarine:
  name: submarine
  length: 70
  density: 1025
  # Hull, equipment and trim water without the main-ballast water. Volume:
  # the boat is neutrally buoyant with full tanks, (2.7e6 + 1025 * 300) / 1025.
  # CG: 0.3 m below the axis; aft of the CB by the moment of the tank water
  # (4.5 m * 307.5 t), so the flooded boat floats level. Inertia about the
  # origin (the CB): radii of gyration 0.33 D, 0.26 L, 0.26 L plus the CG
  # offset's parallel-axis terms. ESTIMATES (the STR's are not published).
  dry:
    mass: 2.7e6
    centre_of_gravity: [-0.5125, 0, 0.3]
    inertia: [3.0243e7, 9.00952e8, 9.00709e8]
    volume: 2934.146
    centre_of_buoyancy: [0, 0, 0]
    gravity: 9.80665
  # Four main ballast tanks, fore and aft, 300 m^3 in all, 7.2 m high (0.9 D)
  # about the axis; blown from 1500 kg of air (A.9-A.11). ESTIMATES.
  ballast:
    tanks:
      - {volume: 90, centroid: [25, 0, 0], height: 7.2}
      - {volume: 90, centroid: [20, 0, 0], height: 7.2}
      - {volume: 60, centroid: [-20, 0, 0], height: 7.2}
      - {volume: 60, centroid: [-25, 0, 0], height: 7.2}
    reservoir_air_mass: 1500
    blowing_constant: 0.1
    # blow_start_time: set by the case (not blown unless it says so)
  coefficients:
    table: suboff-coefficients.csv
    configuration: "Config 1: fully appended WITH ring wing 1"     # vertical plane
    horizontal_configuration: "Config 2: fully appended WITH ring wing 1"
    # The horizontal-plane rotary and added-mass terms mirrored from the
    # vertical plane (body of revolution; the sail breaks this: ESTIMATES).
    mirror_horizontal_plane: true
    values:
      # K'_v, the sail's rolling derivative, which sets the roll stability of
      # a rising boat (seed 5.2). The STR-like sail (NACA 0020, chord 1.5 D =
      # 12 m, span 6/7 D = 6.86 m on the 4 m hull radius) has 4.03 times
      # SUBOFF's sail planform area in L^2 and its centre of area 1.27 times
      # higher in L, at the same effective aspect ratio (2 span / chord 1.14
      # against 1.12). Strip theory scales the sail's part by 4.03 * 1.27 =
      # 5.11: Roddy's hull + sail K'_v less the bare hull's (Config 4 - 3),
      # (-0.000697 + 0.000019) * 5.11, plus the bare hull's -0.000019.
      # ESTIMATE (SUBOFF's own sail: -0.000697).
      K_v: -0.00348
      Y_vdot: -0.0193     # ESTIMATE: Y_vdot / m ~ -1.13 with the sail (seed appendix B)
      K_pdot: -1.0e-5     # ESTIMATE
      K_p: -1.0e-4        # ESTIMATE
      X_udot: -0.0005     # ESTIMATE (Lamb's k1 for L/D 8.75, in m')
      X_uu: -0.00277      # ESTIMATE: 250 kN of resistance at 6 m/s
      Z_w|w|: -0.05       # ESTIMATE (cross-flow drag)
      M_w|w|: -0.01       # ESTIMATE: fins aft, the cross-flow moment restores
      Y_v|v|: -0.05       # ESTIMATE
      N_v|v|: 0.01        # ESTIMATE: mirror of M_w|w|
  control_surfaces:
    Z_deltas: -0.005603   # Roddy
    M_deltas: -0.002409   # Roddy
    Y_deltar: 0.01241     # ILLUSTRATIVE (SUBOFF's are not published)
    N_deltar: -0.00624    # ILLUSTRATIVE
    X_deltas_deltas: -0.002   # ILLUSTRATIVE
    X_deltar_deltar: -0.002   # ILLUSTRATIVE
    stern_plane_limit: 30
    rudder_limit: 35
    stall_angle: 30
  propeller:
    diameter: 5
    thrust_coefficients: [0.60, -0.35, -0.05]   # ILLUSTRATIVE K_T(J)
    torque_coefficients: [0.11, -0.05, -0.01]   # ILLUSTRATIVE K_Q(J)
    # J_bs from the thrust that balances X_uu's resistance at 6 m/s (A.8).
    self_propulsion_resistance: {force: 250421.85, speed: 6}
  actuators:
    stern_planes: {natural_frequency: 2.0, damping_ratio: 0.7, rate_limit: 5, lower_limit: -30, upper_limit: 30}
    rudder: {natural_frequency: 2.0, damping_ratio: 0.7, rate_limit: 5, lower_limit: -35, upper_limit: 35}
    bow_planes: {natural_frequency: 2.0, damping_ratio: 0.7, rate_limit: 5, lower_limit: -30, upper_limit: 30}
    speed: {natural_frequency: 0.3, damping_ratio: 0.9, rate_limit: 0.1, lower_limit: 0, upper_limit: 10}
  integrator:
    corrector: newton
    min_correctors: 2
    max_correctors: 10
    position_tolerance: 7.0e-5     # 1e-6 L (seed)
    angle_tolerance: 1.0e-6
