# Google Benchmark programs of the musculoskeletal jaw: speed is reported, never enforced.
find_package(benchmark REQUIRED)
file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE jawsim::plugin benchmark::benchmark jawsim_warnings)
  target_compile_definitions(${_name} PRIVATE JAWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              JAWSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
endforeach()
