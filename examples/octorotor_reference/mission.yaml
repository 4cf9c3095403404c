# The reference mission of Salazar et al. 2020 (Section 7): the PPNNPPNN
# octorotor flies a cornfield survey, fault-free and with rotor 1 blocked.
# Every key is documented in docs/mission.md ("The mission file"). Paths are
# relative to this file.

airframe: ../../airframes/octo_ppnnppnn.urdf
gravity: 9.81                # [m/s^2]

simulation:
  integration_step: 0.005    # RK4 step of the nonlinear plant (7)-(19) [s], finer than the inner sample
  output_sample: 0.25        # CSV and plot sample [s]

controller:                  # cascade LQR, Section 3 and Table 3
  inner_sample: 0.05         # t_s_i [s]
  outer_sample: 0.25         # t_s_o [s]
  Q_in: [100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6]   # over [z phi theta psi vz p q r]
  R_in: [1, 1, 1, 1]
  Q_o: [1, 1, 1, 1]          # over [x y vx vy]
  R_o: [1, 1]
  max_tilt: 0.35             # limit of the outer loop's attitude references [rad]

trajectory:                  # Fig. 5: grid (lawnmower) path over a 3000 m^2 field at 10 m
  type: lawnmower
  field_length: 60           # along x [m]
  field_width: 50            # along y [m]  (60 x 50 = 3000 m^2)
  lane_spacing: 10           # [m]
  altitude: 10               # [m]
  duration: 684              # t_f [s]; the cruise speed is solved so that the path takes t_f
  max_acceleration: 0.5      # [m/s^2]
  corners: smooth            # rest-to-rest cosine legs, turns in place (step | ramp: constant-speed legs
                             # whose velocity reference steps or ramps at the corners; docs/prognostics.md)
  yaw_rate: 0.3              # yaw turns at the corners, yaw follows the path [rad/s]
  climb_speed: 1.0           # take-off and landing [m/s]
  hold: 1.0                  # hold after the climb and after every turn [s]

reliability:                 # Section 5, eqs. (34)-(37), Table 3
  initial: [0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72]   # R_i^0, rotors 1..8
  lambda0: 1.86e-4           # baseline failure rate [1/s]
  beta: 3
  gamma: 323
  R_th: 0.6
  beta_factor: 10            # beta is 10 times larger once R_i < R_th (Section 7.1)
  # Reading of the load terms of (36) (docs/prognostics.md): time_average =
  # the running time averages G_u = (1/t) int u_T/u_max, G_du = (1/t) int
  # |du_T/dt| / (c u_max), each in [0, 1]. The one free constant c
  # (udot_ref_per_umax) is calibrated once against the given row of Table 2
  # (nominal, fault-free) by `hamr calibrate examples/octorotor_reference/mission.yaml`
  # and kept fixed for every other case and scenario.
  reading: time_average
  # The load-rate signal (docs/prognostics.md, "The load-rate signal"): the
  # thrust band-limited at rate_cutoff and gated at rate_gate u_max before its
  # variation is counted, so that the rate term sees the load cycles of the
  # manoeuvres, not the sample rate or the sensor noise (0 and 0: every
  # sample-to-sample change, the paper's literal reading).
  rate_cutoff: 0.2           # [Hz]
  rate_gate: 0.01            # fraction of u_max
  udot_ref_per_umax: 0.258468 # c [1/s]

fdd:                         # fault detection and diagnosis
  type: fixed_delay          # the paper's: an oracle reporting each fault a fixed delay later
  detection_delay: 1.0       # the FDD reports a fault 1 s after it occurs (Section 7.3)

# Beyond the paper (docs/fault_tolerance.md). These are the defaults: the
# paper's exact-state, instant-rotor model.
sensors: none                # or {type: imu_gnss, ...}: IMU, RTK GNSS, attitude reference + Kalman filters
plant:
  motor_dynamics: none       # or first_order: RotorS's timeConstantUp/Down from the airframe file

loss_of_control:             # stated criterion on the vehicle's state: any of these ends the run
  max_attitude: 1.0          # |phi| or |theta| above 1 rad
  max_position_error: 10.0   # [m]
  # An allocation criterion (max_unallocated: N, unallocated_duration: S) can be
  # added; it is off here because it judges the allocator, not the vehicle
  # (docs/readings.md, "Loss of control").

cases:                       # Section 6; docs/readings.md "Which allocation each case uses"
  Nominal: {policy: Nominal}                      # W_inv = I, generalized inverse (27)
  A:   {policy: A}                                # (42), one weight matrix, (27)
  A*:  {policy: A*}                               # Algorithm 1, (44): W1 (42), W2 (45)
  B:   {policy: B}                                # (43), one weight matrix, (27)
  B*:  {policy: B*}                               # Algorithm 1, (44): W1 (43), W2 (46)
  A2:  {policy: A, algorithm2: true}              # Case A with I_B from Algorithm 2
  A*2: {policy: A*, algorithm2: true}             # Case A* with I_B from Algorithm 2
  FT:  {policy: B*, saturation: prioritized}      # beyond the paper: B*'s weights, prioritised desaturation
  FT-INDI: {policy: B*, saturation: prioritized, inner: indi}  # FT with the incremental (INDI) inner loop (docs/indi.md)
  # Beyond the paper (docs/optimal_allocation.md): the exact QP (OA) over the
  # predicted loss of R_S (41), (36)-(37), and of the weakest rotor's t_m;
  # weight w trades the two, `hamr pareto` sweeps it.
  Optimal: {policy: optimal, weight: 0.4, authority: 0.0, concentration: 20.0, saturation: prioritized}

scenarios:
  fault_free:
    faults: []
    cases: [Nominal, A, A*, B, B*, Optimal]
  faulty:
    faults:
      - {rotor: 1, time: 120.0, effectiveness: 0.0}   # rotor 1 blocked at 120 s
    cases: [Nominal, A, A2, A*2, B, B*, FT, FT-INDI, Optimal]
  # Beyond the paper: the same flights with noisy sensors, the Kalman filters
  # and the residual detector instead of the exact state and the oracle.
  # Their runs and table rows are written; their figures only with plots: true
  # (each scenario's 6-7 figures double the command's time).
  fault_free_detector:
    faults: []
    sensors: {type: imu_gnss, seed: 1}
    fdd: {type: residual}
    cases: [B*, FT]
    plots: false
  faulty_detector:
    faults:
      - {rotor: 1, time: 120.0, effectiveness: 0.0}
    sensors: {type: imu_gnss, seed: 1}
    fdd: {type: residual}
    cases: [B*, FT]
    plots: false
