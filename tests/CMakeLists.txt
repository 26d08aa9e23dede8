find_package(GTest REQUIRED)
find_package(rapidcheck QUIET)
include(GoogleTest)

# The core-only build (AFMPC_CORE_ONLY; docs/embedded.md): the float host build of the core,
# compiled as the firmware (float, -fno-exceptions, -fno-rtti), runs these tests, which use the
# core alone and state their tolerances for either scalar (docs/embedded.md "Float host build").
if(AFMPC_CORE_ONLY)
  add_library(afmpc_test_support STATIC support/allocation_counter.cpp)
  target_include_directories(afmpc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(afmpc_test_support PUBLIC afmpc_core afmpc_warnings)
  file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
  add_executable(afmpc_test_core ${core_sources})
  target_link_libraries(afmpc_test_core PRIVATE afmpc_test_support GTest::gtest_main)
  gtest_discover_tests(afmpc_test_core DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endif()
# tests/core replays tests/data/embedded with firmware/replay.hpp, in either build.
function(afmpc_core_test_settings target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/firmware ${PROJECT_SOURCE_DIR}/tests/data/embedded)
  if(AFMPC_CORE_NO_EXCEPTIONS)
    target_compile_definitions(${target} PRIVATE AFMPC_TEST_CORE_HAS_EXCEPTIONS=0)
  else()
    target_compile_definitions(${target} PRIVATE AFMPC_TEST_CORE_HAS_EXCEPTIONS=1)
  endif()
endfunction()
if(AFMPC_CORE_ONLY)
  afmpc_core_test_settings(afmpc_test_core)
  return()
endif()

# Shared test support: a global allocation counter (to prove step()/solve() allocate nothing).
add_library(afmpc_test_support STATIC support/allocation_counter.cpp)
target_include_directories(afmpc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(afmpc_test_support PUBLIC afmpc afmpc_warnings)

# One test executable per module folder: tests/<module>/*.cpp -> afmpc_test_<module>.
file(GLOB AFMPC_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${AFMPC_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND NOT dir MATCHES "/support$")
    get_filename_component(module ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(afmpc_test_${module} ${sources})
      target_link_libraries(afmpc_test_${module} PRIVATE afmpc_test_support GTest::gtest_main
                            yaml-cpp nlohmann_json::nlohmann_json fmt::fmt)
      target_compile_definitions(afmpc_test_${module} PRIVATE
        AFMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        AFMPC_CLI_PATH="$<$<TARGET_EXISTS:afmpc_cli>:$<TARGET_FILE:afmpc_cli>>")
      if(rapidcheck_FOUND)
        target_link_libraries(afmpc_test_${module} PRIVATE rapidcheck)
      endif()
      # One PCH for all test programs with the same flags and definitions: the first one builds
      # it. tests/core has definitions of its own (afmpc_core_test_settings) and no PCH.
      if(module STREQUAL "core")
        afmpc_core_test_settings(afmpc_test_core)
      elseif(NOT afmpc_test_pch_owner)
        set(afmpc_test_pch_owner afmpc_test_${module})
        afmpc_precompile_headers(${afmpc_test_pch_owner} EXTRA <gtest/gtest.h> <filesystem> <random> <sstream>)
      else()
        afmpc_reuse_precompiled_headers(afmpc_test_${module} ${afmpc_test_pch_owner})
      endif()
      if(module STREQUAL "report")
        # The tests on the paper-only reproduction share one run of it (a static in the test
        # program): one ctest entry runs them in one process instead of three reproductions.
        # The whole reproduction is the longest test: with the paper one it gets a COST, so that
        # ctest starts both first (a fresh tree has no timing data) instead of leaving them last.
        set(shared_reproduction "Reproduction.ReportPuts*:Reproduction.TheReadingOf*:Reproduction.WritesReport*")
        set(whole_reproduction "Reproduction.RunsEveryShippedScenarioWithAllItsControllers")
        gtest_discover_tests(afmpc_test_${module} DISCOVERY_TIMEOUT 60
                             TEST_FILTER "-${shared_reproduction}:${whole_reproduction}" PROPERTIES LABELS ${module})
        add_test(NAME Reproduction.PaperReportTests COMMAND afmpc_test_${module} --gtest_filter=${shared_reproduction})
        add_test(NAME ${whole_reproduction} COMMAND afmpc_test_${module} --gtest_filter=${whole_reproduction})
        set_tests_properties(Reproduction.PaperReportTests PROPERTIES LABELS ${module} COST 100)
        set_tests_properties(${whole_reproduction} PROPERTIES LABELS ${module} COST 1000)
      else()
        gtest_discover_tests(afmpc_test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${module})
      endif()
    endif()
  endif()
endforeach()

# The cli tests run the built afmpc binary (AFMPC_CLI_PATH): build it first.
if(TARGET afmpc_test_cli AND TARGET afmpc_cli)
  add_dependencies(afmpc_test_cli afmpc_cli)
endif()

# The repository stands alone: scripts/check-standalone.sh on throwaway trees, and on this one.
add_test(NAME scripts.check_standalone_cases
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/check_standalone_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/check-standalone.sh)
add_test(NAME scripts.repository_stands_alone COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-standalone.sh)
set_tests_properties(scripts.check_standalone_cases scripts.repository_stands_alone PROPERTIES LABELS scripts)

# The code-footprint tool of docs/qp-solver.md ("Cold caches") on a hand-written callgrind file.
add_test(NAME scripts.qp_code_footprint
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/qp_code_footprint_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/qp-code-footprint.py)
set_tests_properties(scripts.qp_code_footprint PROPERTIES LABELS scripts)

# E1-E4 give bit for bit the recorded results (tests/data/paper_world/README.md).
if(TARGET afmpc_cli)
  add_test(NAME scripts.paper_world_unchanged
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/paper_world_digest_test.sh
                   $<TARGET_FILE:afmpc_cli> ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.paper_world_unchanged PROPERTIES LABELS scripts)
endif()

# The core-only builds (docs/embedded.md): the float host build of the core with the tests of
# tests/core, and the Cortex-M4F firmware under QEMU (skipped without the toolchain or QEMU).
# Not in the sanitizer tree (scripts/ci-extra.sh): they build their own trees.
if(NOT AFMPC_SANITIZE)
  add_test(NAME core.float_build
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/float_core_test.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR}/float-core ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_COMPILER_LAUNCHER}")
  add_test(NAME firmware.qemu
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/embedded-test.sh ${PROJECT_BINARY_DIR}/firmware)
  # Each builds a tree of its own (minutes): started first, like the reproduction (COST).
  set_tests_properties(core.float_build PROPERTIES LABELS core TIMEOUT 1200 COST 500)
  set_tests_properties(firmware.qemu PROPERTIES LABELS firmware TIMEOUT 1800 SKIP_RETURN_CODE 77 COST 500)
endif()

# The Python module's tests and examples (AFMPC_PYTHON; tests/python/CMakeLists.txt).
if(TARGET afmpc_python)
  add_subdirectory(python)
endif()

# scripts/slurm/ on a throwaway single-node Slurm cluster; skipped without slurm-wlm and munge. Not
# in the sanitizer tree (scripts/ci-extra.sh): it tests the job scripts, which the Release tree does.
if(TARGET afmpc_cli AND NOT AFMPC_SANITIZE)
  add_test(NAME scripts.slurm_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/slurm_test.sh $<TARGET_FILE:afmpc_cli>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(scripts.slurm_campaign PROPERTIES LABELS "scripts;slurm" SKIP_RETURN_CODE 77
                                                         TIMEOUT 180 RUN_SERIAL TRUE)
endif()

# examples/custom_horizon_policy.cpp: a horizon rule added in one file, built and run.
add_executable(afmpc_example_custom_horizon_policy ${PROJECT_SOURCE_DIR}/examples/custom_horizon_policy.cpp)
target_link_libraries(afmpc_example_custom_horizon_policy PRIVATE afmpc afmpc_warnings)
add_test(NAME examples.custom_horizon_policy COMMAND afmpc_example_custom_horizon_policy)
set_tests_properties(examples.custom_horizon_policy PROPERTIES LABELS examples)
# examples/custom_controller.cpp: a controller type added in one file, built and run.
add_executable(afmpc_example_custom_controller ${PROJECT_SOURCE_DIR}/examples/custom_controller.cpp)
target_link_libraries(afmpc_example_custom_controller PRIVATE afmpc afmpc_warnings)
add_test(NAME examples.custom_controller COMMAND afmpc_example_custom_controller)
set_tests_properties(examples.custom_controller PROPERTIES LABELS examples)
# examples/custom_observer.cpp: an observer law added in one file, built and run.
add_executable(afmpc_example_custom_observer ${PROJECT_SOURCE_DIR}/examples/custom_observer.cpp)
target_link_libraries(afmpc_example_custom_observer PRIVATE afmpc afmpc_warnings)
add_test(NAME examples.custom_observer COMMAND afmpc_example_custom_observer)
set_tests_properties(examples.custom_observer PROPERTIES LABELS examples)
