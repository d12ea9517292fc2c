cmake_minimum_required(VERSION 3.25)
project(jawsim VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Simulator of the human masticatory system with FEM TMJ disks")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JAWSIM_BUILD_TESTS "Build the unit, verification and scenario tests" ON)
option(JAWSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(JAWSIM_BUILD_PLUGIN "Build the plugin library and the jawsim executable" ON)
option(JAWSIM_WERROR "Treat warnings in project code as errors" OFF)
option(JAWSIM_USE_OPENMP "Multithreaded FEM assembly (bitwise deterministic)" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
include(GNUInstallDirs)
include(JawsimWarnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD UMFPACK)
if(JAWSIM_USE_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()
include(JawsimSimbody)
find_program(JAWSIM_TETGEN_EXECUTABLE tetgen
             DOC "TetGen program, run as a separate process (AGPL-3: never linked)")

# The shared anatomical data (../shared beside the repository): the converters read it at
# build time (models/), the tests read it and skip when it is absent.
set(JAWSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "Shared anatomical data (model conversion and tests are skipped when it is absent)")

add_subdirectory(fem_disk)
if(JAWSIM_BUILD_PLUGIN)
  add_subdirectory(plugin)
  add_subdirectory(models)
endif()

if(JAWSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(JawsimAddTest)
  add_subdirectory(tests)
endif()

# --- Package config: find_package(jawsim) from another project -------------------------------
include(CMakePackageConfigHelpers)
set(JAWSIM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/jawsim")
configure_package_config_file(cmake/jawsim-config.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/jawsim-config.cmake"
  INSTALL_DESTINATION "${JAWSIM_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/jawsim-config-version.cmake"
  COMPATIBILITY SameMinorVersion)
install(EXPORT jawsim-targets NAMESPACE jawsim:: DESTINATION "${JAWSIM_INSTALL_CMAKEDIR}")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/jawsim-config.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/jawsim-config-version.cmake"
              cmake/FindSuiteSparse.cmake
        DESTINATION "${JAWSIM_INSTALL_CMAKEDIR}")
