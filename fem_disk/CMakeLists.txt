# jawsim::fem_disk — pure numerics and geometry (Eigen + SuiteSparse; runs `tetgen` as a program).
file(GLOB_RECURSE JAWSIM_FEM_DISK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(fem_disk ${JAWSIM_FEM_DISK_SOURCES})
add_library(jawsim::fem_disk ALIAS fem_disk)
set_target_properties(fem_disk PROPERTIES OUTPUT_NAME jawsim_fem_disk EXPORT_NAME fem_disk)
target_include_directories(fem_disk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fem_disk
  PUBLIC Eigen3::Eigen SuiteSparse::CHOLMOD SuiteSparse::UMFPACK
  PRIVATE $<BUILD_INTERFACE:jawsim_warnings> ${CMAKE_DL_LIBS})
if(JAWSIM_USE_OPENMP)
  target_link_libraries(fem_disk PUBLIC OpenMP::OpenMP_CXX)
  target_compile_definitions(fem_disk PUBLIC JAWSIM_HAVE_OPENMP=1)
endif()
if(JAWSIM_TETGEN_EXECUTABLE)
  target_compile_definitions(fem_disk PRIVATE JAWSIM_DEFAULT_TETGEN="${JAWSIM_TETGEN_EXECUTABLE}")
endif()

install(TARGETS fem_disk EXPORT jawsim-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(JAWSIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
