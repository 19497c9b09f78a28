find_package(GTest REQUIRED)
include(GoogleTest)
# Every tests/*_test.cpp is part of the suite.
file(GLOB EHS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(ehs_tests ${EHS_TEST_SOURCES})
# Never in a unity build (scripts/sanitize.sh builds the libraries that way): each test file keeps
# its own helpers (Cli, TempDir, ...) in an anonymous namespace.
set_target_properties(ehs_tests PROPERTIES UNITY_BUILD OFF)
target_link_libraries(ehs_tests PRIVATE ehs::tune ehs::batch ehs::sweep ehs::dakota ehs::identify ehs::mpi_message Ceres::ceres Eigen3::Eigen GTest::gtest_main)  # Eigen: plant_test.cpp
# fuzzylite (Debian libfuzzylite-dev) loads the exported FLL in export_test.cpp.
find_library(FUZZYLITE_LIB fuzzylite REQUIRED)
find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h REQUIRED)
target_link_libraries(ehs_tests PRIVATE ehs::report ${FUZZYLITE_LIB})
target_include_directories(ehs_tests SYSTEM PRIVATE ${FUZZYLITE_INCLUDE_DIR})
target_compile_definitions(ehs_tests PRIVATE EHS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EHS_CLI="$<TARGET_FILE:ehstune>")
add_dependencies(ehs_tests ehstune)
gtest_discover_tests(ehs_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The x86-64 lane kernels built with -mavx2/-mavx512f define only their own symbols
# (scripts/check-lane-symbols.sh says why).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_test(NAME LaneKernels.DefineOnlyTheirOwnSymbols
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-lane-symbols.sh ${PROJECT_BINARY_DIR})
  # The same at -O0 (a Debug build), whatever this build's own optimisation level.
  add_test(NAME LaneKernels.DefineOnlyTheirOwnSymbolsAtO0
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-lane-symbols.sh --O0 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
endif()
