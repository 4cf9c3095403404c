add_subdirectory(generated_airframe)    # airframes linked by name through generated headers
add_subdirectory(octorotor_reference)   # the reference mission's calibration tool
