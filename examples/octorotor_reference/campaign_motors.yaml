# The reference campaign (campaign.yaml) with the rotor speed as a state: the
# first-order response of RotorS's motor blocks (timeConstantUp/Down of the
# airframe file; docs/fault_tolerance.md) instead of the paper's instant
# thrust; the paper's fixed 1 s FDD delay, exact state. 36 fault sets x 8
# cases (the paper's, FT and FT-INDI) = 288 runs.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_motors.yaml -j2 -o out/campaign_motors

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
detection_delays: [1.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT, FT-INDI]
plant: {motor_dynamics: first_order}
