# canyon_test(name SOURCES ... DEPS ... [LABELS ...]): one gtest binary, every case its own ctest.
include(GoogleTest)

# Test code is compiled at -O1: the code under test is the libraries' (at the build type's
# level, -O2 in Release); the test bodies only set up and compare. -O1 instead of -O2/-O3 saves
# ~a third of their compile time, i.e. minutes of a clean `make test` on 2 cores.
set(CANYON_TEST_OPT_FLAGS -O1 CACHE STRING "Optimisation flags of the test binaries' own code")

# Every test binary reuses one precompiled header (the common headers plus gtest) instead of
# building its own: 30+ per-target PCH compiles cost minutes of a clean build on 2 cores. When a
# target's flags make the shared PCH unusable, GCC says so (-Winvalid-pch) and parses the
# headers normally, so this never changes behaviour.
if(CANYON_PCH AND NOT TARGET canyon_test_pch)
  add_library(canyon_test_pch STATIC ${PROJECT_SOURCE_DIR}/tests/util/test_pch.cc)
  target_link_libraries(canyon_test_pch PRIVATE GTest::gtest Eigen3::Eigen
                                                nlohmann_json::nlohmann_json)
  target_compile_features(canyon_test_pch PUBLIC cxx_std_20)
  target_compile_options(canyon_test_pch PRIVATE -Wall -Wextra ${CANYON_TEST_OPT_FLAGS})
  if(CANYON_SANITIZE)
    target_compile_options(canyon_test_pch PRIVATE -fsanitize=${CANYON_SANITIZE}
                           -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  endif()
  target_precompile_headers(canyon_test_pch PRIVATE ${CANYON_PCH_HEADERS} <gtest/gtest.h>)
endif()

function(canyon_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} canyon_test_util GTest::gtest GTest::gtest_main)
  if(CANYON_PCH)
    # canyon_target_options without its own PCH: reuse the shared test one.
    set(CANYON_PCH OFF)
    canyon_target_options(${name})
    set(CANYON_PCH ON)
    target_link_libraries(${name} PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
    target_precompile_headers(${name} REUSE_FROM canyon_test_pch)
    add_dependencies(${name} canyon_test_pch)  # the Makefile generator needs the order spelt out
  else()
    canyon_target_options(${name})
  endif()
  target_compile_options(${name} PRIVATE ${CANYON_TEST_OPT_FLAGS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(props TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND props LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES ${props})
endfunction()
