# Fault campaign on the reference mission (Salazar et al. 2020, Section 7):
# every single and every double rotor failure of the PPNNPPNN octorotor
# (8 + 28 fault sets) at 120 s, reported by the FDD 1 s later, flown under
# every allocation case of the faulty scenario: 36 x 6 = 216 runs of 684 s.
# For each run the compiler's prediction (the remaining rotors controllable
# at rated thrust, ACAI > 0) is set beside the flight's outcome. Every key is
# documented in docs/campaigns.md ("The campaign file"). Paths are relative to this file.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign.yaml -o out/campaign

mission: mission.yaml          # airframe, controller, trajectory, reliability and cases come from it
fault_sets: {sizes: [1, 2]}    # every single and double failure; or {sets: [[1], [1, 2]]}
fault_times: [120.0]           # [s], inside the mission [0, t_f)
detection_delays: [1.0]        # FDD delay [s]
effectiveness: 0.0             # remaining effectiveness of a failed rotor (0 = blocked)
policies: [Nominal, A, A2, A*2, B, B*]   # case names of the mission file
random_initial_reliability: {samples: 0, seed: 1, min: 0.7, max: 1.0}   # 0 samples: the mission's R_i^0
