# A user's project: finds the installed ompl_hnt and plans with it, built with the compiler's default flags.
cmake_minimum_required(VERSION 3.16)
project(ompl_hnt_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ompl_hnt REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ompl_hnt::ompl_hnt)
