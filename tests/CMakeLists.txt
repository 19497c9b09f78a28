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

# ctest labels (docs/testing.md): every test gets one kind, `unit` (in-process, fast), `cli` (runs
# the ehstune binary) or `client` (runs a client program: cc, octave, fuzzylite, mpirun, gnuplot,
# nm), and `slow` besides when it takes more than about 2 s alone, in which case a unit test is
# `slow` only, so that `ctest -L unit` runs in seconds and `ctest -LE slow` is the quick suite.
# Rules by test name (a parameterized instance's "Prefix/" is ignored), the first match wins;
# anything unmatched is `unit`. ctest applies them to the discovered tests (labels.cmake).
set(EHS_TEST_LABEL_RULES
  # slow, by name
  "^(LanesEveryIsa[.]|Lanes[.]PlantTermsAreBitIdenticalInEveryKernel|Tune[.](Ceres|OneAndTwoThreads|ChatteringWeight|ParallelMultiStart|CobylaBeatsTheHeuristicSetOnTheSmPreset)|Identify[.](ResultIsBitIdentical|StandardErrorsShrink|EstimatesAreWithinThree|RecoversTheTruth)|Front[.]|ConstraintHolds[.]|Replicas[.](TuneIsBitIdentical|TunedResultReports)|Scenarios[.]TuningReports|FisExport[.]ItsSemantics|Constraints[.]EffortAndMaxErrorLimitsHold)" "slow"
  "^Documents[.]" "cli:slow"
  "^OctaveFis[.]" "client:slow"
  "^(Hostile[.](EveryCommandRefusesSpecialInputsAtOnce|OutputsNeverReplaceSpecialFiles)|BatchCli[.](Interrupt|Resume|OutputsAreIdentical)|BatchShard[.]Shards|IdentifyCli[.]TraceInFittedConfig)" "cli:slow"
  # clients
  "^(CExport|PrecisionExport|FuzzyliteCli|Mpi|Report|ReportErrors|ReportDocument|ReportOptimised|ReportFront|ReportPhase|ReportDefault|ReportCli|IdentifyReport)[.]" "client"
  "^Hostile[.](Report|Gnuplot)" "client"
  # the ehstune binary
  "^(BadConfig|TableCommand|BatchCli|BatchShard|Cli|CliSignal|CExportCli|ConstraintCli|DakotaCli|DakotaExamples|IdentifyCli|PaperCli|Hostile)[.]" "cli"
  "^(BundledConfigs[.]SimulateWritesTraceAndValidJson|BatchPlan[.]SmokeJobsFileParses|Constraints[.]ContinuationClimbs|DakotaParams[.](OlderFiles|BatchFileHoldsSeveralSets|ResultsFileFormat)|DakotaParams[.].*Cli|DakotaDriver[.]DivergedRunIsFailOrItsValues|Docs[.]CliReferenceIsCurrent|Faults[.]CliOutputHasNoNanOrNull|PrecisionArithmetic[.]CentresThatCollapse|PrecisionConfig[.]|Sweep[.]Cli)" "cli"
)
set(EHS_TEST_LABELS_SCRIPT ${CMAKE_CURRENT_BINARY_DIR}/labels.cmake)
file(WRITE ${EHS_TEST_LABELS_SCRIPT} "set(rules \"${EHS_TEST_LABEL_RULES}\")\n")
file(APPEND ${EHS_TEST_LABELS_SCRIPT} [=[
list(LENGTH rules n)
math(EXPR last "${n} - 1")
foreach(t IN LISTS ehs_tests_TESTS)
  string(REGEX REPLACE "^[A-Za-z0-9_]+/" "" bare "${t}")
  set(labels unit)
  foreach(i RANGE 0 ${last} 2)
    math(EXPR j "${i} + 1")
    list(GET rules ${i} pattern)
    if(bare MATCHES "${pattern}")
      list(GET rules ${j} labels)
      string(REPLACE ":" ";" labels "${labels}")
      break()
    endif()
  endforeach()
  set_tests_properties("${t}" PROPERTIES LABELS "${labels}")
endforeach()
]=])
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${EHS_TEST_LABELS_SCRIPT})
# The x86-64 lane kernels built with -mavx2/-mavx512f define only their own symbols
# (scripts/check-lane-symbols.sh says why).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  add_test(NAME LaneKernels.DefineOnlyTheirOwnSymbols
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-lane-symbols.sh ${PROJECT_BINARY_DIR})
  # The same at -O0 (a Debug build), whatever this build's own optimisation level.
  add_test(NAME LaneKernels.DefineOnlyTheirOwnSymbolsAtO0
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-lane-symbols.sh --O0 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
  set_tests_properties(LaneKernels.DefineOnlyTheirOwnSymbols PROPERTIES LABELS client)
  set_tests_properties(LaneKernels.DefineOnlyTheirOwnSymbolsAtO0 PROPERTIES LABELS "client;slow")
endif()
