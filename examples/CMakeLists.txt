add_subdirectory(generated_airframe)    # airframes linked by name through generated headers
