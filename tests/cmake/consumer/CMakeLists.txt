# A project outside jawsim that uses the installed package: find_package(jawsim) must give
# working jawsim::fem_disk and jawsim::plugin targets.
cmake_minimum_required(VERSION 3.25)
project(jawsim_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(jawsim 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE jawsim::fem_disk jawsim::plugin)
