# The reference campaign (campaign.yaml) flown without the paper's oracle:
# noisy sensors (IMU, RTK GNSS, attitude reference; Kalman filters) feed the
# controller, and the residual detector finds and isolates the failed rotors
# from the measured accelerations (docs/fault_tolerance.md). 36 fault sets x
# 8 cases (the paper's, FT and FT-INDI) = 288 faulty runs, every one with the
# sensor noise of seed 1; then 50 fault-free runs x 8 cases = 400 runs,
# fault-free run k with the noise of seed 1 + k, to count the detector's false
# alarms: 688 runs. summary.json "detection" counts false alarms, missed faults,
# wrong rotors and the detection times (docs/campaigns.md "Detection"). The
# detection_delay column is unused with this detector.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_detector.yaml -j2 -o out/campaign_detector

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT, FT-INDI]
sensors: {type: imu_gnss, seed: 1}
fdd: {type: residual}
fault_free: {first_seed: 1, runs: 50}   # seeds 1 .. 50, each flown under every case
