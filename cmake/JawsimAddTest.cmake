# jawsim_add_test(NAME name SOURCES a.cpp... LIBS lib... [LABELS l...])
# One GoogleTest executable per test source; each TEST becomes its own ctest case.
include(GoogleTest)
# JAWSIM_SHARED_DIR is defined in the top-level CMakeLists.txt (the model converters use it too).
function(jawsim_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main jawsim_warnings)
  target_include_directories(${T_NAME} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${T_NAME} PRIVATE
    JAWSIM_SHARED_DIR="${JAWSIM_SHARED_DIR}"
    JAWSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    JAWSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    JAWSIM_TETGEN_EXECUTABLE="${JAWSIM_TETGEN_EXECUTABLE}")
  # ctest -j2 runs two tests at once on two cores: one OpenMP thread each, unless a test asks
  # for threads explicitly (the determinism test does), so no test spins against another.
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600 ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

# jawsim_add_tests_in(DIR LIBS ... [LABELS ...]): one test executable per test_*.cpp in DIR
# (recursively), named after its path, so adding a test file needs no CMake edit.
function(jawsim_add_tests_in dir)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp")
  foreach(_src ${_sources})
    file(RELATIVE_PATH _rel "${CMAKE_CURRENT_SOURCE_DIR}" "${_src}")
    string(REGEX REPLACE "\\.cpp$" "" _name "${_rel}")
    string(REPLACE "/" "_" _name "${_name}")
    jawsim_add_test(NAME ${_name} SOURCES ${_src} LIBS ${T_LIBS} LABELS ${T_LABELS})
  endforeach()
endfunction()
