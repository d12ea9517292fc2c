# jawsim::plugin and the `jawsim` executable.
find_package(tinyxml2 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(ZLIB REQUIRED)  # deflate for the PNG pictures of `jawsim report`
if(NOT TARGET jawsim_simbody)
  message(FATAL_ERROR "jawsim: the plugin needs Simbody 3.7 (Debian: libsimbody-dev)")
endif()

file(GLOB_RECURSE JAWSIM_PLUGIN_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(plugin ${JAWSIM_PLUGIN_SOURCES})
add_library(jawsim::plugin ALIAS plugin)
set_target_properties(plugin PROPERTIES OUTPUT_NAME jawsim_plugin EXPORT_NAME plugin)
target_include_directories(plugin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(plugin PUBLIC jawsim::fem_disk tinyxml2::tinyxml2 jawsim_simbody
                             PRIVATE urdfdom::urdfdom_model ZLIB::ZLIB
                             PRIVATE $<BUILD_INTERFACE:jawsim_warnings>)
target_compile_definitions(plugin PRIVATE JAWSIM_VERSION="${PROJECT_VERSION}")
# `jawsim convert` defaults to the build's shared data folder (only the CLI source needs it).
set_source_files_properties(src/cli/cli.cpp PROPERTIES
  COMPILE_DEFINITIONS "JAWSIM_DEFAULT_SHARED_DIR=\"${JAWSIM_SHARED_DIR}\"")

file(GLOB JAWSIM_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(jawsim ${JAWSIM_CLI_SOURCES})
target_link_libraries(jawsim PRIVATE jawsim::plugin jawsim_warnings)

install(TARGETS plugin jawsim EXPORT jawsim-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(JAWSIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
