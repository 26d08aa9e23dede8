find_package(benchmark REQUIRED)
# Each bench/<name>.cpp is one Google Benchmark program afmpc_bench_<name>; built, not run by ctest.
file(GLOB AFMPC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${AFMPC_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(afmpc_bench_${name} ${source})
  target_link_libraries(afmpc_bench_${name} PRIVATE afmpc benchmark::benchmark afmpc_warnings)
  target_compile_definitions(afmpc_bench_${name} PRIVATE AFMPC_QP_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/qp"
                                                    AFMPC_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")
endforeach()
