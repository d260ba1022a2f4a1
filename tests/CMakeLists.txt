include(GoogleTest)

# Unit tests: one file per unit under tests/unit, Eigen/yaml libraries only.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(pfdrive_unit_tests ${UNIT_TEST_SOURCES} ${PFDRIVE_SANITIZER_SOURCES})
target_link_libraries(pfdrive_unit_tests PRIVATE pfdrive_core pfdrive_scenario pfdrive_planner pfdrive_control pfdrive_baselines pfdrive_driver pfdrive_eval
  GTest::gtest GTest::gtest_main)
target_compile_definitions(pfdrive_unit_tests PRIVATE
  PFDRIVE_SOURCE_ROOT="${PFDRIVE_SOURCE_ROOT}" PFDRIVE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PFDRIVE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out")
target_include_directories(pfdrive_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(pfdrive_unit_tests DISCOVERY_TIMEOUT 60)

# The AVX2 and AVX-512 builds of the PF kernel's lanes define only code of their instruction set
# (src/CMakeLists.txt).
if(TARGET pfdrive_pf_lanes_avx2)
  add_test(NAME PfLanes.Avx2BuildDefinesOnlyAvx2Code
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_isa_symbols.sh avx2 $<TARGET_OBJECTS:pfdrive_pf_lanes_avx2>)
endif()
if(TARGET pfdrive_pf_lanes_avx512)
  add_test(NAME PfLanes.Avx512BuildDefinesOnlyAvx512Code
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_isa_symbols.sh avx512 $<TARGET_OBJECTS:pfdrive_pf_lanes_avx512>)
endif()

# Integration tests: the real pfdrive binary on real headless SUMO.
file(GLOB INTEGRATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/integration/*.cpp)
add_executable(pfdrive_integration_tests ${INTEGRATION_TEST_SOURCES} ${PFDRIVE_SANITIZER_SOURCES})
target_link_libraries(pfdrive_integration_tests PRIVATE pfdrive_core pfdrive_scenario pfdrive_eval
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(pfdrive_integration_tests PRIVATE
  PFDRIVE_SOURCE_ROOT="${PFDRIVE_SOURCE_ROOT}" PFDRIVE_BINARY="$<TARGET_FILE:pfdrive>"
  PFDRIVE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data" PFDRIVE_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}/out"
  PFDRIVE_REFERENCE_BLAS="${PFDRIVE_REFERENCE_BLAS}")
target_include_directories(pfdrive_integration_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(pfdrive_integration_tests pfdrive)
gtest_discover_tests(pfdrive_integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
# After the discovered tests: the long ones labelled (tests/long_tests.cmake).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/long_tests.cmake)
