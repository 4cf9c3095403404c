# campaign_detector.yaml with the rotor speed as a state (RotorS's first-order
# motor response, docs/fault_tolerance.md): noisy sensors, Kalman filters,
# the residual detector and motor lag together. 36 fault sets x 8 cases (the
# paper's, FT and FT-INDI) = 288 runs.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_detector_motors.yaml -j2 -o out/campaign_detector_motors

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT, FT-INDI]
sensors: {type: imu_gnss, seed: 1}
plant: {motor_dynamics: first_order}
fdd: {type: residual}
