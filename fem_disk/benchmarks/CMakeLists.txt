# Google Benchmark programs: speed is reported, never enforced by tests.
find_package(benchmark REQUIRED)
file(GLOB _bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE jawsim::fem_disk benchmark::benchmark jawsim_warnings)
  target_compile_definitions(${_name} PRIVATE JAWSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endforeach()
