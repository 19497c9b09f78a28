# A downstream controller project that uses an installed ehstune:
#   cmake -S examples/controller -B build-controller -DCMAKE_PREFIX_PATH=/where/ehstune/is/installed
#   cmake --build build-controller && ./build-controller/controller results/paper/fl_equal.cobyla.json
cmake_minimum_required(VERSION 3.20)
project(ehs_controller_example LANGUAGES CXX)

find_package(ehstune 0.1 CONFIG REQUIRED)

add_executable(controller controller.cpp)
# ehs::ehs: the config loader, the TSK compensator and the closed loop (its strict floating-point
# flags come with it, so the compensator evaluates bit for bit as in ehstune); ehs::tune: the
# tuned-result document (it links NLopt and Ceres, which the package finds for us).
target_link_libraries(controller PRIVATE ehs::ehs ehs::tune)
