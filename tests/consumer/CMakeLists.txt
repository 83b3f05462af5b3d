# A project that depends on an installed marsim (tests/install_consumer.sh):
# find_package(marsim) and the umbrella target marsim::sim.
cmake_minimum_required(VERSION 3.18)
project(marsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_EXTENSIONS ON)  # marsim's headers use __float128
find_package(marsim 0.1 REQUIRED)
add_executable(fly_apoapsis fly_apoapsis.cc)
target_link_libraries(fly_apoapsis PRIVATE marsim::sim)
