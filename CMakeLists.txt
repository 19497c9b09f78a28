cmake_minimum_required(VERSION 3.20)
project(ehstune VERSION 0.1.0 LANGUAGES CXX)

# Floating point: the FL + paired-fuzzy closed loops are chaotic (docs/MODEL.md section 8):
# FMA contraction alone moves their MSE by ~0.6 %. Every build uses the same strict flags,
# never -ffast-math or -march=native, so results match across machines and build types.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

option(EHS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(EHS_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(EHS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(EHS_WITH_MPI "Build ehstune with MPI (batch and sweep over mpirun/srun ranks; Debian libopenmpi-dev)" OFF)
# A unity build unless told otherwise: CMake merges up to 8 sources of a target into one
# translation unit, so the heavy headers (Ceres, nlohmann/json, Eigen) are parsed once per 8
# files; a clean build on 2 cores takes about a third less time (the sanitizer build went from
# ~17 to 10.7 min). The results are the same bit for bit (strict floating point above). The
# lane kernels and the test files are never merged (their own properties). For file-by-file
# incremental builds while editing: -DCMAKE_UNITY_BUILD=OFF.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON CACHE BOOL "Unity build (merge the sources of each target)")
endif()

add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra)
if(EHS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
include(GNUInstallDirs)

# --- core library: plant, controllers, compensator, simulator, config, evaluator ---
add_library(ehs
  src/config/config.cpp
  src/config/json_text.cpp
  src/config/json_reader.cpp
  src/config/fuzzy_section.cpp
  src/config/plant_section.cpp
  src/config/controller_section.cpp
  src/config/tuning_section.cpp
  src/config/presets.cpp
  src/config/scenarios.cpp
  src/config/config_reference.cpp
  src/fuzzy/precision.cpp
  src/sim/simulator.cpp
  src/sim/lanes.cpp
  src/sim/lane_kernel.cpp
  src/sim/lane_kernel_generic.cpp
  src/sim/metrics.cpp
  src/io/atomic_file.cpp
  src/io/input_file.cpp
  src/eval/evaluator.cpp
  src/eval/parameterization.cpp
)
add_library(ehs::ehs ALIAS ehs)
# Each lane kernel is a translation unit of its own: its types carry the file's Isa tag
# (lane_kernel.inc), which a unity build (-DCMAKE_UNITY_BUILD=ON, scripts/sanitize.sh) would mix.
set_source_files_properties(src/sim/lane_kernel_generic.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The lane kernels of x86-64 (src/sim/lane_kernel.cpp): each file compiled for its instruction
# set, chosen at run time; the portable kernel above is built on every target.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  target_sources(ehs PRIVATE src/sim/lane_kernel_sse2.cpp src/sim/lane_kernel_avx2.cpp src/sim/lane_kernel_avx512.cpp)
  # (-Wno-psabi: 8-lane vectors are passed only between functions forced inline, never by ABI.)
  set_source_files_properties(src/sim/lane_kernel_generic.cpp src/sim/lane_kernel_sse2.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
  set_source_files_properties(src/sim/lane_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-Wno-psabi")
  set_source_files_properties(src/sim/lane_kernel_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
  # (Source files with their own compile options are never merged by CMAKE_UNITY_BUILD.)
  target_compile_definitions(ehs PRIVATE EHS_LANES_X86)
  if(EHS_SANITIZE)
    # ASan takes its slow path (__asan_loadN, ~100x) for every 32- and 64-byte access, and the
    # suite would run for hours through these kernels. The same kernel code (lane_kernel.inc) is
    # checked under ASan through the sse2 and generic kernels, which tests/lanes_test.cpp runs;
    # UBSan stays on here too.
    set_property(SOURCE src/sim/lane_kernel_avx2.cpp src/sim/lane_kernel_avx512.cpp APPEND PROPERTY COMPILE_OPTIONS
                 -fno-sanitize=address)
  endif()
endif()
target_include_directories(ehs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ehs PUBLIC cxx_std_20)
target_link_libraries(ehs PUBLIC nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
target_compile_definitions(ehs PUBLIC EHS_VERSION="${PROJECT_VERSION}")
# The compensator and the closed loop are header templates compiled in the user's project too:
# an installed ehs::ehs passes on the strict floating-point flags, so a controller built against
# it evaluates them bit for bit as ehstune does (the build tree sets them for every target above).
target_compile_options(ehs INTERFACE $<INSTALL_INTERFACE:-ffp-contract=off;-fno-fast-math>)

add_subdirectory(optimizers)

# --- tuning: the problem, multi-start and the tuned-result document, over the optimizers ---
add_library(ehs_tune src/tune/tuner.cpp src/tune/methods.cpp src/tune/start_points.cpp src/tune/ceres_search.cpp
                     src/tune/sensitivity.cpp src/tune/result.cpp src/tune/start_set.cpp src/tune/summary.cpp src/tune/front.cpp)
add_library(ehs::tune ALIAS ehs_tune)
target_link_libraries(ehs_tune PUBLIC ehs::optimizers)

# --- batch: concurrent tuning jobs with resume, summaries, Pareto sweeps ---
add_library(ehs_batch src/batch/jobs_file.cpp src/batch/resume.cpp src/batch/scheduler.cpp src/batch/batch_report.cpp
                      src/batch/batch_summary.cpp src/batch/shards.cpp src/batch/pareto_batch.cpp)
add_library(ehs::batch ALIAS ehs_batch)
target_link_libraries(ehs_batch PUBLIC ehs::tune)

# --- sweep: Monte-Carlo distribution of one config's metrics over sampled plant variations ---
add_library(ehs_sweep src/sweep/sweep.cpp)
add_library(ehs::sweep ALIAS ehs_sweep)
target_link_libraries(ehs_sweep PUBLIC ehs::tune)

# --- reports (Markdown/HTML with gnuplot plots) and fuzzylite/MATLAB exports ---
add_library(ehs_report
  src/report/report.cpp
  src/report/report_inputs.cpp
  src/report/classify.cpp
  src/report/table1.cpp
  src/report/sections.cpp
  src/report/gnuplot_script.cpp
  src/report/plots/common.cpp
  src/report/plots/tracking.cpp
  src/report/plots/error.cpp
  src/report/plots/control.cpp
  src/report/plots/phase.cpp
  src/report/plots/membership.cpp
  src/report/plots/convergence.cpp
  src/report/plots/tradeoff.cpp
  src/report/plots/switching.cpp
  src/report/plots/identification.cpp
  src/report/document.cpp
  src/report/gnuplot.cpp
  src/report/export.cpp
  src/report/export_c.cpp
  src/report/export_c_precision.cpp)
add_library(ehs::report ALIAS ehs_report)
target_include_directories(ehs_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/report)  # its private headers
target_link_libraries(ehs_report PUBLIC ehs::tune)

# --- Dakota analysis driver: parameters/results files, variables and responses mapping ---
add_library(ehs_dakota src/dakota/params.cpp src/dakota/driver.cpp)
add_library(ehs::dakota ALIAS ehs_dakota)
target_link_libraries(ehs_dakota PUBLIC ehs::tune)

# --- identification: the plant fitted to measured records (Ceres, autodiff through plant.hpp) ---
add_library(ehs_identify src/identify/data.cpp src/identify/identify.cpp)
add_library(ehs::identify ALIAS ehs_identify)
target_link_libraries(ehs_identify PUBLIC ehs::ehs PRIVATE Ceres::ceres Eigen3::Eigen)

# --- MPI messages: the typed encoding between ranks (MPI-free: tested in the plain build) ---
add_library(ehs_mpi_message src/mpi/message.cpp)
add_library(ehs::mpi_message ALIAS ehs_mpi_message)
target_link_libraries(ehs_mpi_message PUBLIC ehs::ehs)

# --- CLI: a thin main over the libraries ---
add_executable(ehstune src/cli/main.cpp src/cli/cli_common.cpp src/cli/simulate_command.cpp src/cli/tune_command.cpp
                       src/cli/report_command.cpp src/cli/export_command.cpp src/cli/batch_command.cpp
                       src/cli/pareto_command.cpp src/cli/sweep_command.cpp src/cli/dakota_command.cpp
                       src/cli/identify_command.cpp)
target_link_libraries(ehstune PRIVATE ehs::identify)
target_link_libraries(ehstune PRIVATE ehs::tune ehs::batch ehs::sweep CLI11::CLI11)
target_link_libraries(ehstune PRIVATE ehs::report)  # `ehstune report` / `ehstune export`
target_link_libraries(ehstune PRIVATE ehs::dakota)  # `ehstune dakota-driver`
# MPI touches only the executable (the CLI and the farms in src/mpi/), so switching EHS_WITH_MPI on
# in an existing build rebuilds those files, and the libraries and tests stay MPI-free.
if(EHS_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only; no deprecated C++ bindings
  find_package(MPI 3.0 REQUIRED COMPONENTS CXX)
  target_sources(ehstune PRIVATE src/mpi/farm.cpp src/mpi/command.cpp src/mpi/batch_farm.cpp src/mpi/sweep_farm.cpp
                                 src/mpi/fault_injection.cpp)
  target_link_libraries(ehstune PRIVATE ehs::mpi_message MPI::MPI_CXX)
  target_compile_definitions(ehstune PRIVATE EHS_WITH_MPI=1)
endif()

# --- install: ehstune, the public headers, the libraries and the CMake package `ehstune` ---
# A controller project: find_package(ehstune CONFIG REQUIRED) and link ehs::ehs (compensator,
# closed loop, config loader) or ehs::tune, ehs::batch, ehs::sweep, ehs::report, ehs::dakota.
set_target_properties(ehs_optimizers PROPERTIES EXPORT_NAME optimizers)
set_target_properties(ehs_tune PROPERTIES EXPORT_NAME tune)
set_target_properties(ehs_batch PROPERTIES EXPORT_NAME batch)
set_target_properties(ehs_sweep PROPERTIES EXPORT_NAME sweep)
set_target_properties(ehs_report PROPERTIES EXPORT_NAME report)
set_target_properties(ehs_dakota PROPERTIES EXPORT_NAME dakota)
install(TARGETS ehs ehs_optimizers ehs_tune ehs_batch ehs_sweep ehs_report ehs_dakota ehs_identify
        EXPORT ehstuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS ehstune RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ehs optimizers/include/ehs DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
set(EHS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ehstune)
install(EXPORT ehstuneTargets NAMESPACE ehs:: DESTINATION ${EHS_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/ehstuneConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ehstuneConfig.cmake
                              INSTALL_DESTINATION ${EHS_CMAKE_DIR})
# 0.x: a minor version may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ehstuneConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ehstuneConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ehstuneConfigVersion.cmake
        DESTINATION ${EHS_CMAKE_DIR})

if(EHS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EHS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
option(EHS_BUILD_FUZZ "Build the libFuzzer config-loader target (needs clang)" OFF)
if(EHS_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
