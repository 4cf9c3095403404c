# The libraries, in dependency order. Data flows one way:
# airframe file -> compiled airframe -> controller/allocator/reliability -> simulation -> reports.
add_subdirectory(core)            # hamr::core            rotor sets, errors
add_subdirectory(exact)           # hamr::exact           the only CGAL translation unit
add_subdirectory(airframe)        # hamr::airframe        URDF + RotorS loader, B_str
add_subdirectory(controllability) # hamr::controllability ACAI, path/cut set enumeration
add_subdirectory(reliability)     # hamr::reliability     structure function, meshes, (34)-(37)
add_subdirectory(control)         # hamr::control         DARE, LQR, cascade controller
add_subdirectory(allocation)      # hamr::allocation      generalized inverse, Algorithm 1, policies
add_subdirectory(sim)             # hamr::sim             nonlinear model, faults, FDD
add_subdirectory(mission)         # hamr::mission         mission files, runs, reports
add_subdirectory(campaign)        # hamr::campaign        fault campaigns: plan, executor, results
