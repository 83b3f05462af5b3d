# The worked example of marsim's C++ API (docs/api.md), built against an
# installed marsim:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=P && cmake --build build
#   build/fly_scenario P/share/marsim/scenarios/mars_woolley.ini summary.json
cmake_minimum_required(VERSION 3.18)
project(marsim_example_fly_scenario LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_EXTENSIONS ON)  # marsim's headers use __float128 (GNU extensions)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(marsim 0.1 REQUIRED)
add_executable(fly_scenario fly_scenario.cc)
# What it includes, each library by name (marsim::sim would bring them all).
target_link_libraries(fly_scenario PRIVATE marsim::scenario marsim::flight marsim::guidance marsim::atmosphere)
