# Tests mirror the source tree. Every tests/<dir>/**/test_*.cpp is its own executable.
jawsim_add_tests_in(fem_disk LIBS jawsim::fem_disk LABELS fem_disk)
jawsim_add_tests_in(verification LIBS jawsim::fem_disk LABELS verification)
if(JAWSIM_BUILD_PLUGIN)
  jawsim_add_tests_in(plugin LIBS jawsim::plugin LABELS plugin)
endif()
if(TARGET jawsim_simbody)
  jawsim_add_tests_in(cmake LIBS jawsim_simbody LABELS toolchain)
endif()
