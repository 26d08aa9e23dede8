cmake_minimum_required(VERSION 3.25)
project(afmpc VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Disturbance-observer-based adaptive fuzzy MPC for quadrotor attitude control")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AFMPC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AFMPC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(AFMPC_BUILD_APPS "Build the afmpc command-line tool" ON)
option(AFMPC_WERROR "Treat warnings in the project's own code as errors" ON)
option(AFMPC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AFMPC_FUZZ "Build the libFuzzer targets of fuzz/ (clang only)" OFF)
option(AFMPC_PYTHON "Build the afmpc Python module (pybind11; docs/python.md)" OFF)
option(AFMPC_QP_PORTABLE "QP solver: plain C++ two-lane helpers instead of GCC vector extensions (same results, bit for bit)" OFF)
# The QP's compile-time kernels (src/qp/block_kernel.cpp: n = 9, and n = m = 3) beside the
# run-time one: faster on the host; the firmware has the run-time kernel alone (flash).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(afmpc_fixed_kernels_default OFF)
else()
  set(afmpc_fixed_kernels_default ON)
endif()
option(AFMPC_QP_FIXED_SIZE_KERNELS "QP solver: compile-time kernels for the default MPC sizes (OFF: the run-time kernel alone, less code)"
       ${afmpc_fixed_kernels_default})
# The QP's independent-block split (qp::Settings::decompose): it pays for QPs that fall apart
# (the hover-model MPC's three axes), not for the fuzzy model's coupled one; the firmware runs
# DO-AFMPC without it (its buffers are 1.8 KB of RAM: docs/embedded.md "RAM").
option(AFMPC_QP_BLOCK_SPLIT "QP solver: split independent blocks (OFF: always one QP, less code and RAM)"
       ${afmpc_fixed_kernels_default})
# The QP solver's capacity (include/afmpc/qp/types.hpp): every buffer of the solver, its result
# and the stack of a solve are sized for these maxima, so a firmware sets them to its own QP's size
# (docs/embedded.md "RAM"); MPC's control horizon is at most min(both) / 3.
set(AFMPC_QP_MAX_VARIABLES 48 CACHE STRING "QP solver capacity: most variables of a QP, 1 .. 64")
set(AFMPC_QP_MAX_CONSTRAINTS 192 CACHE STRING "QP solver capacity: most constraint rows of a QP, 1 .. 1024")
if(NOT AFMPC_QP_MAX_VARIABLES MATCHES "^[0-9]+$" OR AFMPC_QP_MAX_VARIABLES LESS 1 OR AFMPC_QP_MAX_VARIABLES GREATER 64)
  message(FATAL_ERROR "AFMPC_QP_MAX_VARIABLES is '${AFMPC_QP_MAX_VARIABLES}': expected an integer in 1 .. 64 "
                      "(the solver's masks hold 64 variables)")
endif()
if(NOT AFMPC_QP_MAX_CONSTRAINTS MATCHES "^[0-9]+$" OR AFMPC_QP_MAX_CONSTRAINTS LESS 1 OR AFMPC_QP_MAX_CONSTRAINTS GREATER 1024)
  message(FATAL_ERROR "AFMPC_QP_MAX_CONSTRAINTS is '${AFMPC_QP_MAX_CONSTRAINTS}': expected an integer in 1 .. 1024")
endif()
if(AFMPC_QP_FIXED_SIZE_KERNELS AND (AFMPC_QP_MAX_VARIABLES LESS 9 OR AFMPC_QP_MAX_CONSTRAINTS LESS 9))
  message(FATAL_ERROR "AFMPC_QP_FIXED_SIZE_KERNELS needs AFMPC_QP_MAX_VARIABLES and AFMPC_QP_MAX_CONSTRAINTS >= 9 "
                      "(its kernels are for n = 9 and n = m = 3); got ${AFMPC_QP_MAX_VARIABLES} and "
                      "${AFMPC_QP_MAX_CONSTRAINTS}")
endif()
# The core alone (docs/embedded.md): afmpc::core and the tests that apply to it, Eigen the only
# dependency; the float host build and the firmware are such builds.
option(AFMPC_CORE_ONLY "Build only the core (afmpc::core) and the tests that apply to it (Eigen only)" OFF)
set(AFMPC_SCALAR double CACHE STRING "The core's scalar type, double or float (float: AFMPC_CORE_ONLY)")
set_property(CACHE AFMPC_SCALAR PROPERTY STRINGS double float)
option(AFMPC_CORE_NO_EXCEPTIONS "Compile the core with -fno-exceptions -fno-rtti, as the firmware" OFF)
if(NOT AFMPC_SCALAR MATCHES "^(double|float)$")
  message(FATAL_ERROR "AFMPC_SCALAR is '${AFMPC_SCALAR}': expected double or float")
endif()
if(AFMPC_SCALAR STREQUAL "float" AND NOT AFMPC_CORE_ONLY)
  message(FATAL_ERROR "AFMPC_SCALAR=float needs AFMPC_CORE_ONLY=ON: the simulator, I/O and reports are double")
endif()
if(AFMPC_CORE_ONLY)
  set(AFMPC_BUILD_APPS OFF)
  set(AFMPC_BUILD_BENCHMARKS OFF)
  set(AFMPC_PYTHON OFF)
  set(AFMPC_FUZZ OFF)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
if(NOT AFMPC_CORE_ONLY)
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(TBB REQUIRED)
  find_package(SDPA REQUIRED)  # LMI solves of the stability certificate (analysis module)
endif()
include(PrecompiledHeaders)

# Warning flags for the project's own targets only.
add_library(afmpc_warnings INTERFACE)
target_compile_options(afmpc_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${AFMPC_WERROR}>:-Werror>)
if(AFMPC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# The library, in two targets (docs/architecture.md, "Targets"):
#  - afmpc_core (afmpc::core): the controllers and what they are made of (model, fuzzy, qp, mpc,
#    observer, pid, cascade, control), on Eigen alone: what a flight controller links;
#  - afmpc (afmpc::afmpc): the rest (sim, io, report, analysis) on yaml-cpp, JSON, fmt, TBB and
#    SDPA, linking the core publicly, so a consumer of afmpc::afmpc gets everything as before.
set(AFMPC_CORE_MODULES model fuzzy qp mpc observer pid cascade control)
set(AFMPC_CORE_SOURCES "")
foreach(module ${AFMPC_CORE_MODULES})
  file(GLOB_RECURSE module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${module}/*.cpp)
  list(APPEND AFMPC_CORE_SOURCES ${module_sources})
endforeach()
file(GLOB_RECURSE AFMPC_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM AFMPC_SOURCES ${AFMPC_CORE_SOURCES})

add_library(afmpc_core ${AFMPC_CORE_SOURCES})
add_library(afmpc::core ALIAS afmpc_core)
set_target_properties(afmpc_core PROPERTIES EXPORT_NAME core)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # Bare metal (firmware/cortex-m4f.cmake): no position-independent code; the stack use of
  # every function beside its object (-fstack-usage, read by scripts/embedded-test.sh).
  target_compile_options(afmpc_core PRIVATE -fstack-usage)
else()
  set_target_properties(afmpc_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
target_include_directories(afmpc_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(afmpc_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:afmpc_warnings>)
target_compile_features(afmpc_core PUBLIC cxx_std_20)
# float: every scalar of the core is single precision (include/afmpc/scalar.hpp); unsuffixed
# constants too, so that no expression of the core is promoted to double; the QP's two lanes
# are plain structs (the vector-extension path is written for double's SSE2 comparisons).
if(AFMPC_SCALAR STREQUAL "float")
  target_compile_definitions(afmpc_core PUBLIC AFMPC_SCALAR_FLOAT)
  target_compile_options(afmpc_core PRIVATE -fsingle-precision-constant)
endif()
if(AFMPC_QP_PORTABLE OR AFMPC_SCALAR STREQUAL "float")
  target_compile_definitions(afmpc_core PRIVATE AFMPC_QP_PORTABLE)  # src/qp/lanes.hpp
endif()
target_compile_definitions(afmpc_core PRIVATE AFMPC_QP_FIXED_SIZE_KERNELS=$<BOOL:${AFMPC_QP_FIXED_SIZE_KERNELS}>)
# PUBLIC: the capacity sizes types of the public headers (qp::Result), and the split is the default of
# qp::Settings::decompose, which a consumer must see alike.
target_compile_definitions(afmpc_core PUBLIC AFMPC_QP_MAX_VARIABLES=${AFMPC_QP_MAX_VARIABLES}
                                             AFMPC_QP_MAX_CONSTRAINTS=${AFMPC_QP_MAX_CONSTRAINTS}
                                             AFMPC_QP_BLOCK_SPLIT=$<BOOL:${AFMPC_QP_BLOCK_SPLIT}>)
if(AFMPC_CORE_NO_EXCEPTIONS)
  target_compile_options(afmpc_core PRIVATE -fno-exceptions -fno-rtti)
endif()
afmpc_precompile_headers(afmpc_core)

if(NOT AFMPC_CORE_ONLY)
  add_library(afmpc ${AFMPC_SOURCES})
  add_library(afmpc::afmpc ALIAS afmpc)
  target_link_libraries(afmpc PUBLIC afmpc_core PRIVATE yaml-cpp nlohmann_json::nlohmann_json fmt::fmt TBB::tbb SDPA::SDPA
                        $<BUILD_INTERFACE:afmpc_warnings>)
  set_target_properties(afmpc PROPERTIES POSITION_INDEPENDENT_CODE ON)
  afmpc_precompile_headers(afmpc)
endif()

# The commit the build came from, for the reports (configure time; "unknown" outside git).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AFMPC_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR AFMPC_GIT_COMMIT STREQUAL "")
  set(AFMPC_GIT_COMMIT "unknown")
endif()
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/afmpc/version.hpp @ONLY)

if(AFMPC_BUILD_APPS)
  find_package(CLI11 REQUIRED)
  file(GLOB AFMPC_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/afmpc/*.cpp)
  add_executable(afmpc_cli ${AFMPC_APP_SOURCES})
  set_target_properties(afmpc_cli PROPERTIES OUTPUT_NAME afmpc RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  target_link_libraries(afmpc_cli PRIVATE afmpc CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json afmpc_warnings)
  afmpc_precompile_headers(afmpc_cli EXTRA <CLI/CLI.hpp> <fmt/format.h>)
  install(TARGETS afmpc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # `afmpc reproduce` finds the experiment scenarios beside its executable, at the same place
  # relative to it in an install and in a build tree (apps/afmpc/scenario_dir.hpp): installed
  # into <prefix>/share/afmpc/scenarios, and linked from <build>/share/afmpc/scenarios to the source's.
  set(AFMPC_SCENARIOS_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/afmpc/scenarios)
  file(RELATIVE_PATH AFMPC_SCENARIOS_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR}
       ${CMAKE_INSTALL_FULL_DATADIR}/afmpc/scenarios)
  target_compile_definitions(afmpc_cli PRIVATE AFMPC_SCENARIOS_FROM_BIN="${AFMPC_SCENARIOS_FROM_BIN}"
                             AFMPC_SCENARIOS_INSTALL_DIR="${AFMPC_SCENARIOS_INSTALL_DIR}")
  file(GLOB AFMPC_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
  install(FILES ${AFMPC_SCENARIO_FILES} DESTINATION ${AFMPC_SCENARIOS_INSTALL_DIR})
  file(GLOB AFMPC_FLIGHT_SCENARIO_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/flight/*.yaml)
  install(FILES ${AFMPC_FLIGHT_SCENARIO_FILES} DESTINATION ${AFMPC_SCENARIOS_INSTALL_DIR}/flight)
  cmake_path(ABSOLUTE_PATH AFMPC_SCENARIOS_FROM_BIN BASE_DIRECTORY ${PROJECT_BINARY_DIR}/bin NORMALIZE
             OUTPUT_VARIABLE build_scenarios)
  cmake_path(IS_PREFIX PROJECT_BINARY_DIR ${build_scenarios} NORMALIZE build_scenarios_inside)
  if(build_scenarios_inside AND (IS_SYMLINK ${build_scenarios} OR NOT EXISTS ${build_scenarios}))
    cmake_path(GET build_scenarios PARENT_PATH build_scenarios_parent)
    file(MAKE_DIRECTORY ${build_scenarios_parent})
    file(REMOVE ${build_scenarios})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/scenarios ${build_scenarios} SYMBOLIC)
  endif()
endif()

if(AFMPC_PYTHON)
  add_subdirectory(python)
endif()

if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND AFMPC_CORE_ONLY)
  add_subdirectory(firmware)
elseif(NOT AFMPC_CORE_ONLY)
  # Records the closed-loop runs the core-only builds replay (tests/data/embedded/README.md).
  add_executable(afmpc_record_trajectory firmware/tools/record_trajectory.cpp)
  target_link_libraries(afmpc_record_trajectory PRIVATE afmpc afmpc_warnings)
  # Writes the firmware's design data, computed on the host (docs/embedded.md "Design data").
  add_executable(afmpc_firmware_design firmware/tools/design_tables.cpp)
  target_include_directories(afmpc_firmware_design PRIVATE firmware tests/data/embedded)
  target_link_libraries(afmpc_firmware_design PRIVATE afmpc_core afmpc_warnings)
endif()

if(AFMPC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(AFMPC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(AFMPC_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install and export the CMake package: afmpc::core (component core) and afmpc::afmpc (component
# afmpc), each in its own export file so that asking for the core alone finds Eigen alone.
install(TARGETS afmpc_core EXPORT afmpcCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(NOT AFMPC_CORE_ONLY)
  install(TARGETS afmpc EXPORT afmpcTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT afmpcTargets NAMESPACE afmpc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afmpc)
endif()
install(DIRECTORY include/afmpc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/afmpc/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/afmpc)
install(EXPORT afmpcCoreTargets NAMESPACE afmpc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afmpc)
configure_package_config_file(cmake/afmpcConfig.cmake.in ${PROJECT_BINARY_DIR}/afmpcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afmpc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/afmpcConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/afmpcConfig.cmake ${PROJECT_BINARY_DIR}/afmpcConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindSDPA.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/afmpc)
