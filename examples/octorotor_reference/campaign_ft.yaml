# The reference campaign (campaign.yaml) with the paper's fixed 1 s FDD delay,
# flown under the paper's cases, the fault-tolerant case FT (B*'s weights
# with prioritised desaturation, docs/fault_tolerance.md) and FT-INDI (FT
# with the incremental inner loop, docs/indi.md): 36 fault sets x 8 cases =
# 288 runs. Exact state, instant rotors: the paper's model.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_ft.yaml -j2 -o out/campaign_ft

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
detection_delays: [1.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*, FT, FT-INDI]
