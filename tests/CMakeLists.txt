# Tests mirror the source tree. Every tests/<dir>/**/test_*.cpp is its own executable.
jawsim_add_tests_in(fem_disk LIBS jawsim::fem_disk LABELS fem_disk)
jawsim_add_tests_in(verification LIBS jawsim::fem_disk LABELS verification)
if(JAWSIM_BUILD_PLUGIN)
  jawsim_add_tests_in(plugin LIBS jawsim::plugin LABELS plugin)
  # End-to-end runs of the starter scenarios on the converted anatomical model.
  jawsim_add_tests_in(scenarios LIBS jawsim::plugin LABELS scenarios)
  # Plugin and scenario tests may run the built `jawsim` executable and read the model that the
  # build converts from ../shared (when the data is there).
  find_package(ZLIB REQUIRED)  # the report tests decode the PNGs they check
  get_property(_jawsim_test_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_target ${_jawsim_test_targets})
    if(_target MATCHES "^(plugin|scenarios)_")
      add_dependencies(${_target} jawsim)
      if(TARGET fem_jaw_model)
        add_dependencies(${_target} fem_jaw_model)
      endif()
      target_compile_definitions(${_target} PRIVATE JAWSIM_EXECUTABLE="$<TARGET_FILE:jawsim>")
    endif()
    if(_target MATCHES "^plugin_report_")
      target_link_libraries(${_target} PRIVATE ZLIB::ZLIB)
    endif()
  endforeach()
endif()
if(TARGET jawsim_simbody)
  jawsim_add_tests_in(cmake LIBS jawsim_simbody LABELS toolchain)
endif()
if(JAWSIM_BUILD_PLUGIN)
  add_test(NAME PackageConfig.FindPackageFromAnotherProject
           COMMAND "${CMAKE_COMMAND}" -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/package-check -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_package.cmake)
  set_tests_properties(PackageConfig.FindPackageFromAnotherProject PROPERTIES LABELS packaging TIMEOUT 600)
endif()
