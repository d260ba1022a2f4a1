set(PFDRIVE_WARNINGS -Wall -Wextra -Wpedantic)

# Eigen-only core: model, geometry, road, prediction. No SUMO, no Ipopt, no YAML.
add_library(pfdrive_core
  model/vehicle_model.cpp
  model/plant.cpp
  geometry/box.cpp
  road/road.cpp
  prediction/prediction.cpp)
target_include_directories(pfdrive_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfdrive_core PUBLIC Eigen3::Eigen)
target_compile_options(pfdrive_core PRIVATE ${PFDRIVE_WARNINGS})

# Scenario loading and validation (yaml-cpp only here).
add_library(pfdrive_scenario scenario/loader.cpp scenario/generator.cpp)
target_link_libraries(pfdrive_scenario PUBLIC pfdrive_core pfdrive_planner PRIVATE yaml-cpp)
target_compile_options(pfdrive_scenario PRIVATE ${PFDRIVE_WARNINGS})

# The planner interface and what every planner shares (safety checks and the fallback, the cost C, lane
# following, the lane-entry rule). Eigen only.
add_library(pfdrive_planner_common
  planner/planner.cpp
  planner/common/safety.cpp
  planner/common/lane_following.cpp
  planner/common/lane_entry.cpp
  planner/common/cost.cpp)
target_link_libraries(pfdrive_planner_common PUBLIC pfdrive_core)
target_compile_options(pfdrive_planner_common PRIVATE ${PFDRIVE_WARNINGS})

# The particle-filter planner (Algorithms 1 and 2), on the common part. Eigen and xsimd.
# Its data-parallel stages (planner/pf/pf_lanes.hpp) are built for the scalar reference and, on x86-64, for
# SSE2, AVX2 and AVX-512 batches (xsimd), chosen at run time. No FMA anywhere: every instruction set gives the
# same bits. The AVX2 and AVX-512 builds are object libraries of their own, so that a test can list what they
# define (tests/CMakeLists.txt): code of no instruction set compiled with AVX2 could replace the baseline build's
# at link time.
set(PFDRIVE_PF_LANES planner/pf/pf_lanes.cpp planner/pf/pf_lanes_scalar.cpp)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  list(APPEND PFDRIVE_PF_LANES planner/pf/pf_lanes_sse2.cpp)
  add_library(pfdrive_pf_lanes_avx2 OBJECT planner/pf/pf_lanes_avx2.cpp)
  target_link_libraries(pfdrive_pf_lanes_avx2 PRIVATE pfdrive_planner_common pfdrive_xsimd_dep)
  target_compile_options(pfdrive_pf_lanes_avx2 PRIVATE ${PFDRIVE_WARNINGS} -ffp-contract=off -mavx2 -mno-fma)
  list(APPEND PFDRIVE_PF_LANES $<TARGET_OBJECTS:pfdrive_pf_lanes_avx2>)
  # Eigen (of the headers they include) keeps to its baseline build in both: the same alignment of its types as
  # every other translation unit, and no code of its own in their instruction sets.
  target_compile_definitions(pfdrive_pf_lanes_avx2 PRIVATE EIGEN_DONT_VECTORIZE)
  add_library(pfdrive_pf_lanes_avx512 OBJECT planner/pf/pf_lanes_avx512.cpp)
  target_link_libraries(pfdrive_pf_lanes_avx512 PRIVATE pfdrive_planner_common pfdrive_xsimd_dep)
  # AVX-512F has FMA instructions and clang drops it with -mno-fma: here nothing fuses because of
  # -ffp-contract=off and xsimd 8's AVX-512 multiply-add, which is x * y + z. GCC 12 warns of the undefined
  # vectors in its own AVX-512 headers (_mm512_undefined_pd; GCC bug 105593).
  target_compile_options(pfdrive_pf_lanes_avx512 PRIVATE ${PFDRIVE_WARNINGS} -ffp-contract=off
    -mavx512f -mavx512cd -mavx512dq -mavx512bw -Wno-uninitialized -Wno-maybe-uninitialized)
  target_compile_definitions(pfdrive_pf_lanes_avx512 PRIVATE EIGEN_DONT_VECTORIZE)
  list(APPEND PFDRIVE_PF_LANES $<TARGET_OBJECTS:pfdrive_pf_lanes_avx512>)
endif()
set_source_files_properties(planner/pf/pf_lanes.cpp planner/pf/pf_lanes_scalar.cpp planner/pf/pf_lanes_sse2.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
add_library(pfdrive_planner
  planner/pf/pf_params.cpp
  planner/pf/pf_kernel.cpp
  ${PFDRIVE_PF_LANES}
  planner/pf/tree.cpp
  planner/pf/pf_planner.cpp)
target_link_libraries(pfdrive_planner PUBLIC pfdrive_planner_common PRIVATE pfdrive_xsimd_dep)
target_compile_options(pfdrive_planner PRIVATE ${PFDRIVE_WARNINGS})

# The NMPC tracker: the only code that includes Ipopt.
add_library(pfdrive_control control/nmpc_tracker.cpp control/nmpc_transcription.cpp control/mumps_calls.cpp
  control/blas_libraries.cpp)
target_link_libraries(pfdrive_control PUBLIC pfdrive_core pfdrive_planner PRIVATE PkgConfig::IPOPT ${CMAKE_DL_LIBS})
target_compile_options(pfdrive_control PRIVATE ${PFDRIVE_WARNINGS})
# Netlib's reference BLAS and LAPACK under MUMPS and Ipopt, whatever Debian's alternatives point libblas.so.3 and
# liblapack.so.3 at (control/blas_libraries.hpp). Every executable that links the tracker needs both and looks
# for them first in their own directories: a DT_RPATH, which comes before LD_LIBRARY_PATH and also serves the
# shared libraries' own needs of libblas.so.3 and liblapack.so.3.
find_library(PFDRIVE_REFERENCE_BLAS NAMES libblas.so.3 PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/blas
  NO_DEFAULT_PATH)
find_library(PFDRIVE_REFERENCE_LAPACK NAMES liblapack.so.3 PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/lapack
  NO_DEFAULT_PATH)
if(PFDRIVE_REFERENCE_BLAS AND PFDRIVE_REFERENCE_LAPACK)
  get_filename_component(PFDRIVE_REFERENCE_BLAS_DIR "${PFDRIVE_REFERENCE_BLAS}" DIRECTORY)
  get_filename_component(PFDRIVE_REFERENCE_LAPACK_DIR "${PFDRIVE_REFERENCE_LAPACK}" DIRECTORY)
  target_compile_definitions(pfdrive_control PRIVATE PFDRIVE_REFERENCE_BLAS="${PFDRIVE_REFERENCE_BLAS}"
    PFDRIVE_REFERENCE_LAPACK="${PFDRIVE_REFERENCE_LAPACK}")
  target_link_options(pfdrive_control INTERFACE "LINKER:--no-as-needed" "LINKER:--disable-new-dtags"
    "LINKER:-rpath,${PFDRIVE_REFERENCE_LAPACK_DIR}:${PFDRIVE_REFERENCE_BLAS_DIR}")
  target_link_libraries(pfdrive_control PUBLIC "${PFDRIVE_REFERENCE_LAPACK}" "${PFDRIVE_REFERENCE_BLAS}")
else()
  message(WARNING "Netlib's reference BLAS or LAPACK not found (Debian: libblas3, liblapack3): the NMPC uses "
    "whatever libblas.so.3 and liblapack.so.3 are, and deterministic bytes may differ from other machines'")
endif()
# Ipopt's calls of MUMPS, as mumps_calls.cpp takes them: both replacements below are linked into (--undefined: only
# shared libraries call them) and exported from every executable that links the tracker, so that the libraries'
# calls reach them.
find_file(PFDRIVE_DMUMPS_HEADER dmumps_c.h PATHS /usr/include /usr/include/mumps_seq)
set(PFDRIVE_MUMPS_VERSION "")
if(PFDRIVE_DMUMPS_HEADER)
  file(STRINGS "${PFDRIVE_DMUMPS_HEADER}" PFDRIVE_MUMPS_VERSION REGEX "^#define MUMPS_VERSION \"")
endif()
# MUMPS 5.5's save-file size at every call: only against the MUMPS of that version (the header of the MUMPS that
# Ipopt links).
option(PFDRIVE_MUMPS_NO_SAVE_SIZE "Skip MUMPS 5.5's save-file size computation at every call" ON)
if(PFDRIVE_MUMPS_NO_SAVE_SIZE AND PFDRIVE_MUMPS_VERSION MATCHES "\"5\\.5\\.")
  target_compile_definitions(pfdrive_control PUBLIC PFDRIVE_MUMPS_NO_SAVE_SIZE)
  target_link_options(pfdrive_control INTERFACE
    "LINKER:--undefined=__dmumps_save_restore_MOD_dmumps_compute_memory_save"
    "LINKER:--export-dynamic-symbol=__dmumps_save_restore_MOD_dmumps_compute_memory_save")
endif()
# Ipopt's analysis of an unchanged matrix at every solve, answered with the last one: needs the MUMPS header for
# the instance's layout (checked against the library's version at every instance's start).
option(PFDRIVE_MUMPS_REUSE_ANALYSIS "Answer Ipopt's repeated MUMPS analyses of an unchanged matrix" ON)
if(PFDRIVE_MUMPS_REUSE_ANALYSIS AND PFDRIVE_DMUMPS_HEADER)
  get_filename_component(PFDRIVE_DMUMPS_INCLUDE_DIR "${PFDRIVE_DMUMPS_HEADER}" DIRECTORY)
  target_include_directories(pfdrive_control SYSTEM PRIVATE "${PFDRIVE_DMUMPS_INCLUDE_DIR}")
  target_compile_definitions(pfdrive_control PUBLIC PFDRIVE_MUMPS_REUSE_ANALYSIS)
  target_link_options(pfdrive_control INTERFACE "LINKER:--undefined=dmumps_c" "LINKER:--export-dynamic-symbol=dmumps_c")
endif()

# Ego drivers that act every step: lanekeep, and the plan follower that runs a planner.
add_library(pfdrive_driver driver/lanekeep.cpp driver/plan_follower.cpp driver/right_of_way.cpp)
target_link_libraries(pfdrive_driver PUBLIC pfdrive_core pfdrive_planner)
target_compile_options(pfdrive_driver PRIVATE ${PFDRIVE_WARNINGS})

# How a run is judged (metrics, the step sample, faults and incidents) and its outputs. No simulator.
add_library(pfdrive_eval eval/metrics.cpp eval/judge.cpp eval/comfort.cpp eval/trace_writer.cpp eval/plan_writer.cpp eval/events.cpp
  eval/junit.cpp)
target_link_libraries(pfdrive_eval PUBLIC pfdrive_core pfdrive_scenario pfdrive_planner PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(pfdrive_eval PRIVATE ${PFDRIVE_WARNINGS})

# The SUMO bridge: the only code that includes libsumo (headless) and libtraci (sumo-gui). Both libraries
# link into one binary: their APIs live in different namespaces, and what they share (libsumo's data
# types, tcpip) is the same code of the same SUMO version.
add_library(pfdrive_sim sim/sumo_bridge.cpp sim/sumo_bridge_gui.cpp)
target_link_libraries(pfdrive_sim PUBLIC pfdrive_core pfdrive_scenario PRIVATE SUMO::libsumocpp SUMO::libtracicpp)
target_compile_options(pfdrive_sim PRIVATE ${PFDRIVE_WARNINGS})
target_compile_definitions(pfdrive_sim PRIVATE PFDRIVE_SUMO_HOME="${SUMO_HOME_DIR}")

# Embedded default scenario (scenarios/traffic_jam.yaml and the net it names), compiled into the binary.
set(EMBED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp)
add_custom_command(OUTPUT ${EMBED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBED_CPP}
          -DSCENARIO=${PFDRIVE_SOURCE_ROOT}/scenarios/traffic_jam.yaml
          -DNET=${PFDRIVE_SOURCE_ROOT}/sumo_nets/circuit2.net.xml
          -P ${PFDRIVE_SOURCE_ROOT}/scripts/embed.cmake
  DEPENDS ${PFDRIVE_SOURCE_ROOT}/scenarios/traffic_jam.yaml ${PFDRIVE_SOURCE_ROOT}/sumo_nets/circuit2.net.xml
          ${PFDRIVE_SOURCE_ROOT}/scripts/embed.cmake
  COMMENT "Embedding the default scenario")

# The closed loop and the command line.
add_library(pfdrive_app app/runner.cpp app/closed_loop.cpp app/drivers.cpp app/fault_injection.cpp app/live_view.cpp
  app/bench.cpp app/ompl_log.cpp app/sweep.cpp ${EMBED_CPP})
target_link_libraries(pfdrive_app PUBLIC pfdrive_core pfdrive_scenario pfdrive_driver pfdrive_eval pfdrive_sim
  pfdrive_baselines pfdrive_control
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json)
target_compile_options(pfdrive_app PRIVATE ${PFDRIVE_WARNINGS})
target_compile_definitions(pfdrive_app PUBLIC PFDRIVE_VERSION="${PROJECT_VERSION}")

add_executable(pfdrive app/main.cpp ${PFDRIVE_SANITIZER_SOURCES})
target_link_libraries(pfdrive PRIVATE pfdrive_app CLI11::CLI11 spdlog::spdlog
  # Linked now so the set-up proves every dependency; used by the tracker and the baselines.
  PkgConfig::IPOPT pfdrive_ompl_dep)
target_compile_options(pfdrive PRIVATE ${PFDRIVE_WARNINGS})
target_compile_definitions(pfdrive PRIVATE PFDRIVE_SOURCE_ROOT="${PFDRIVE_SOURCE_ROOT}")
set_target_properties(pfdrive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
