# The reference campaign (campaign.yaml) flown without the paper's oracle:
# noisy sensors (IMU, RTK GNSS, attitude reference; Kalman filters) feed the
# controller, and the residual detector finds and isolates the failed rotors
# from the measured accelerations (docs/fault_tolerance.md). 36 fault sets x
# 7 cases (the paper's and FT) = 252 runs; every run draws the same sensor
# noise (seed 1). The detection_delay column is unused with this detector.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_detector.yaml -j2 -o out/campaign_detector

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT]
sensors: {type: imu_gnss, seed: 1}
fdd: {type: residual}
