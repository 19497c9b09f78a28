# libFuzzer target for the config loader. Needs clang: configure a separate build dir with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DEHS_BUILD_FUZZ=ON -DEHS_BUILD_TESTS=OFF -DEHS_BUILD_BENCH=OFF
# (scripts/fuzz.sh does this, builds config_fuzz and runs it).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "EHS_BUILD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(EHS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)

# The library sources the target needs (the whole config loader with its input checks, the
# compensator precisions a fuzzy section names, and the metrics the short run computes), compiled
# with the same instrumentation; not the ehs library target, which is built without it.
file(GLOB EHS_FUZZ_CONFIG_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/config/*.cpp)
add_executable(config_fuzz
  config_fuzz.cpp
  ${EHS_FUZZ_CONFIG_SOURCES}
  ${PROJECT_SOURCE_DIR}/src/sim/metrics.cpp
  ${PROJECT_SOURCE_DIR}/src/fuzzy/precision.cpp
  ${PROJECT_SOURCE_DIR}/src/io/input_file.cpp
)
target_include_directories(config_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(config_fuzz PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(config_fuzz PRIVATE cxx_std_20)
target_compile_options(config_fuzz PRIVATE ${EHS_FUZZ_FLAGS})
target_link_options(config_fuzz PRIVATE ${EHS_FUZZ_FLAGS})
