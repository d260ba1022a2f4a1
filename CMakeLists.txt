cmake_minimum_required(VERSION 3.22)
project(pfdrive VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PFDRIVE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PFDRIVE_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(PFDRIVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# libFuzzer targets on the scenario loader and on the net path (clang only; README, "Fuzzing"): everything
# is instrumented.
option(PFDRIVE_FUZZ "Build the libFuzzer targets on the scenario loader and the net path (needs clang)" OFF)
if(PFDRIVE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
set(PFDRIVE_SANITIZER_SOURCES "")
if(PFDRIVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizers' options and leak suppressions, built into every executable.
  set(PFDRIVE_SANITIZER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/tests/sanitizers/sanitizer_options.cpp)
endif()

# --- dependencies, each found the way its Debian package intends -----------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUMO CONFIG REQUIRED PATHS /usr/share/sumo/cmake)
find_package(ompl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(xsimd 8 REQUIRED)

# OMPL ships no imported target; wrap its variables once so baselines/ links a target like the rest.
add_library(pfdrive_ompl_dep INTERFACE)
target_include_directories(pfdrive_ompl_dep SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(pfdrive_ompl_dep INTERFACE ${OMPL_LIBRARIES})
# Debian's xsimd target lists xtl, header-only and optional, as a library to link (-lxtl): take its headers only.
add_library(pfdrive_xsimd_dep INTERFACE)
get_target_property(PFDRIVE_XSIMD_INCLUDE_DIRS xsimd INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(pfdrive_xsimd_dep SYSTEM INTERFACE ${PFDRIVE_XSIMD_INCLUDE_DIRS})

set(PFDRIVE_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(SUMO_HOME_DIR /usr/share/sumo)

add_subdirectory(src)
add_subdirectory(baselines)

if(PFDRIVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PFDRIVE_FUZZ)
  add_executable(pfdrive_fuzz_scenario tests/fuzz/fuzz_scenario_loader.cpp)
  target_link_libraries(pfdrive_fuzz_scenario PRIVATE pfdrive_scenario)
  target_link_options(pfdrive_fuzz_scenario PRIVATE -fsanitize=fuzzer)
  # The net path: SUMO through the bridge, the circuit, the road, the ego placed (leak suppressions built in).
  add_executable(pfdrive_fuzz_net tests/fuzz/fuzz_net.cpp tests/sanitizers/sanitizer_options.cpp)
  target_link_libraries(pfdrive_fuzz_net PRIVATE pfdrive_sim pfdrive_core)
  target_include_directories(pfdrive_fuzz_net PRIVATE src)
  target_link_options(pfdrive_fuzz_net PRIVATE -fsanitize=fuzzer)
endif()

if(PFDRIVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# The committed nets must be what their plain-XML sources generate: `cmake --build build --target nets`
# regenerates them in place.
add_custom_target(nets
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sumo_nets/build_nets.sh
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/sumo_nets
  COMMENT "netconvert: sumo_nets/*.nod.xml + *.edg.xml -> *.net.xml")
