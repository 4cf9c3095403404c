# The reference campaign (campaign.yaml) flown with five FDD delays, from an
# instantaneous report to the paper's 1 s: 36 fault sets x 5 delays x 6 cases
# = 1080 runs. It separates the causes of the disagreements between the
# compiler's prediction and the flights (summary.json "disagreement_causes"):
# a run lost with the 1 s delay that keeps control with a shorter one is
# attributed to the detection delay, a run lost with every delay while
# another case keeps control to the allocation policy (docs/campaigns.md,
# summary.json `disagreement_causes`).
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_delays.yaml -o out/campaign_delays

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
detection_delays: [0.0, 0.05, 0.25, 0.5, 1.0]
effectiveness: 0.0
policies: [Nominal, A, A2, A*2, B, B*]
random_initial_reliability: {samples: 0, seed: 1, min: 0.7, max: 1.0}
