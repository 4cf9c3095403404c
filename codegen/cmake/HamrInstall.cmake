# hamr_install_package(): `cmake --install build --prefix P` installs
#   P/include/hamr/<module>/...         the public headers of every library
#   P/lib/libhamr_<module>.a            the libraries (static, position independent)
#   P/bin/hamr                          the command-line tool
#   P/lib/cmake/hamr/hamrConfig.cmake   find_package(hamr CONFIG): the targets
#                                       hamr::<module> and hamr::hamr (the tool),
#                                       their dependencies, hamr_add_airframe()
# for every library recorded in HAMR_FRAMEWORK_TARGETS (hamr_framework(), see
# frameworks/CMakeLists.txt) and HAMR_CODEGEN_TARGETS (codegen/CMakeLists.txt),
# from this one place. Target hamr_<module> is exported as hamr::<module>.
#
# The libraries are static: their private dependencies (CGAL behind
# hamr::exact, urdfdom behind hamr::airframe, Boost.Graph, MPI behind
# hamr::campaign, ...) stay out of hamr's headers but must still be linked by
# a consumer, so hamrConfig.cmake finds them (find_dependency).
#
# Each library declares its public headers as PUBLIC include directories under
# the source tree; here they are wrapped in $<BUILD_INTERFACE:...>, the
# installed targets get $<INSTALL_INTERFACE:include>, and the directories are
# installed under include/ (every library's headers live in include/hamr/<module>/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

function(hamr_install_package)
  get_property(frameworks GLOBAL PROPERTY HAMR_FRAMEWORK_TARGETS)
  get_property(codegen GLOBAL PROPERTY HAMR_CODEGEN_TARGETS)
  set(libraries ${frameworks} ${codegen})
  foreach(lib IN LISTS libraries)
    get_target_property(includes ${lib} INTERFACE_INCLUDE_DIRECTORIES)
    set(wrapped "")
    foreach(dir IN LISTS includes)
      string(FIND "${dir}" "${PROJECT_SOURCE_DIR}/" at)
      if(dir MATCHES "^\\$<")
        list(APPEND wrapped "${dir}")
      elseif(at EQUAL 0 AND IS_DIRECTORY "${dir}")
        list(APPEND wrapped "$<BUILD_INTERFACE:${dir}>")
        install(DIRECTORY "${dir}/" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
      else()
        message(FATAL_ERROR "hamr_install_package: ${lib} has the public include directory '${dir}' outside "
                            "the source tree; only <module>/include directories can be installed")
      endif()
    endforeach()
    list(APPEND wrapped "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    string(REGEX REPLACE "^hamr_" "" export_name "${lib}")
    set_target_properties(${lib} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${wrapped}" EXPORT_NAME ${export_name})
  endforeach()
  set_target_properties(hamr PROPERTIES EXPORT_NAME hamr)

  install(TARGETS ${libraries} hamr EXPORT hamrTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hamr)
  install(EXPORT hamrTargets NAMESPACE hamr:: DESTINATION ${config_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/codegen/cmake/hamrConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/cmake/hamrConfig.cmake INSTALL_DESTINATION ${config_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/hamrConfigVersion.cmake
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/cmake/hamrConfig.cmake ${PROJECT_BINARY_DIR}/cmake/hamrConfigVersion.cmake
                ${PROJECT_SOURCE_DIR}/codegen/cmake/HamrAirframe.cmake
                ${PROJECT_SOURCE_DIR}/codegen/cmake/FindBuDDy.cmake
          DESTINATION ${config_dir})
endfunction()
