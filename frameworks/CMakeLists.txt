# The libraries, in dependency order. Data flows one way:
#   airframe file -> compiled airframe -> controller/allocator/reliability
#   -> simulation -> reports.
# Every library here is declared with hamr_framework(<target>), which records
# it for the layering check at the end of the top-level CMakeLists.txt: no
# framework library may link (directly or through another target) a codegen
# target, nor see codegen/'s headers.
function(hamr_framework target)
  set_property(GLOBAL APPEND PROPERTY HAMR_FRAMEWORK_TARGETS ${target})
endfunction()

add_subdirectory(core)            # hamr::core            rotor sets, errors
add_subdirectory(exact)           # hamr::exact           the only CGAL translation unit
add_subdirectory(bdd)             # hamr::bdd             decision diagrams (the only BuDDy translation unit)
add_subdirectory(airframe)        # hamr::airframe        URDF + RotorS loader, B_str
add_subdirectory(allocation)      # hamr::allocation      generalized inverse, Algorithm 1, policies, bounded least squares
add_subdirectory(controllability) # hamr::controllability ACAI, verdict rule, path/cut set enumeration
add_subdirectory(reliability)     # hamr::reliability     structure function, meshes, (34)-(37)
add_subdirectory(compiler)        # hamr::compiler        the compiled airframe (airframe -> controllability -> reliability)
add_subdirectory(control)         # hamr::control         DARE, LQR, cascade controller
add_subdirectory(sim)             # hamr::sim             nonlinear model, motors, sensors, faults, FDD
add_subdirectory(estimation)      # hamr::estimation      state estimator, residual fault detector
add_subdirectory(config)          # hamr::config          YAML input files: strict reader, per-flight settings
add_subdirectory(flightlog)       # hamr::flightlog       PX4 ULog flight logs: reader, writer, PX4 topic layouts
add_subdirectory(mission)         # hamr::mission         mission files, runs, reports
add_subdirectory(campaign)        # hamr::campaign        fault campaigns: plan, executor, results
add_subdirectory(assess)          # hamr::assess          reliability assessment of PX4 flight logs (hamr assess)

foreach(lib core exact bdd airframe controllability reliability compiler control allocation sim estimation config mission campaign
            flightlog assess)
  hamr_framework(hamr_${lib})
endforeach()
