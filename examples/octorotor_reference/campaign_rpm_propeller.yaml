# The same fault sets as campaign_rpm.yaml, but the rotors lose their
# propellers (fault_kind: propeller: the thrust is lost as before, the motors
# keep turning at the commanded speed), flown with the residual and the rpm
# detector (the list form: every run under both). The rpm detector is blind
# to propeller loss by construction: it should miss every fault.
# 36 fault sets x 7 cases x 2 detectors = 504 runs.
#
#   build/bin/hamr campaign examples/octorotor_reference/campaign_rpm_propeller.yaml -j2 -o out/campaign_rpm_propeller

mission: mission.yaml
fault_sets: {sizes: [1, 2]}
fault_times: [120.0]
effectiveness: 0.0
fault_kind: propeller
policies: [Nominal, A, A2, A*2, B, B*, FT]
sensors: {type: imu_gnss, seed: 1}
fdd: [{type: residual}, {type: rpm}]
