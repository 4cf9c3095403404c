# A short variant of the reference mission (examples/octorotor_reference/
# mission.yaml, paper Section 7) for the tests: a 20 m x 10 m field at 5 m,
# 120 s, rotor 1 blocked at 60 s. Everything else (airframe, Table 3
# controller and reliability parameters, cases) is the reference. The
# airframe path is relative to this file.

airframe: ../../../airframes/octo_ppnnppnn.urdf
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

trajectory:                  # a small lawnmower field (the reference: 60 m x 50 m at 10 m, 684 s)
  type: lawnmower
  field_length: 20           # along x [m]
  field_width: 10            # along y [m]
  lane_spacing: 10           # [m]
  altitude: 5                # [m]
  duration: 120              # t_f [s]; the cruise speed is solved so that the path takes t_f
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
  udot_ref_per_umax: 1.75599 # c [1/s]

fdd:
  detection_delay: 1.0       # the FDD reports a fault 1 s after it occurs (Section 7.3)

loss_of_control:             # stated criterion: any of these ends the run
  max_attitude: 1.0          # |phi| or |theta| above 1 rad
  max_position_error: 10.0   # [m]
  max_unallocated: 1.0       # |u_v - B_CA u_T| above 1 (N, N m) ...
  unallocated_duration: 2.0  # ... for 2 s in a row

cases:
  "a,b": {policy: A}
  "say \"hi\"": {policy: B}
  "$(id) `x`": {policy: A*}
  "r\u00e9sum\u00e9": {policy: B*}
  "....": {policy: Nominal}
scenarios:
  "x #1": {faults: [], cases: ["a,b", "....", "r\u00e9sum\u00e9"]}
