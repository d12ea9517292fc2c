# jawsim::simbody — Simbody 3.7 with the compile flags its Debian build needs.
#
# Debian's Simbody 3.7 was built WITHOUT NDEBUG, and SimTK::StateImpl has members that exist
# only when NDEBUG is undefined (fixed upstream after 3.7). A translation unit that includes
# Simbody with -DNDEBUG (CMake's Release default) sees another memory layout and crashes in
# realizeTopology. Every target that includes Simbody links this target, which undefines
# NDEBUG for it; FEM and Eigen code keep NDEBUG. tests/cmake/ guards the trap.
find_package(Simbody 3.7 QUIET)
find_package(urdfdom QUIET)
if(Simbody_FOUND AND NOT TARGET jawsim_simbody)
  add_library(jawsim_simbody INTERFACE)
  target_link_libraries(jawsim_simbody INTERFACE SimTKsimbody SimTKmath SimTKcommon)
  target_compile_options(jawsim_simbody INTERFACE -UNDEBUG)
  install(TARGETS jawsim_simbody EXPORT jawsim-targets)
  message(STATUS "jawsim: Simbody ${Simbody_VERSION} found (NDEBUG is undefined for its users)")
else()
  message(STATUS "jawsim: Simbody not found; the musculoskeletal layers will not build")
endif()
if(urdfdom_FOUND)
  message(STATUS "jawsim: urdfdom found: ${urdfdom_LIBRARIES}")
endif()
