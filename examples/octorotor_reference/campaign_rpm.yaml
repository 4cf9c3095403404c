# The detector campaign (campaign_detector.yaml) with the ESC-telemetry
# detector (fdd: rpm, docs/fault_tolerance.md "The rpm detector") in place of
# the residual one: noisy sensors (seed 1) feed the controller, the detector
# reads the simulated ESC speed telemetry (noise and DShot quantisation from
# the run's sensor seed). 36 fault sets x 7 cases = 252 faulty runs (blocked
# motors: fault_kind motor, the default), then 50 fault-free runs x 7 cases =
# 350 runs for the false alarms: 602 runs.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_rpm.yaml -j2 -o out/campaign_rpm

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT]
sensors: {type: imu_gnss, seed: 1}
fdd: {type: rpm}
fault_free: {first_seed: 1, runs: 50}   # seeds 1 .. 50, each flown under every case
