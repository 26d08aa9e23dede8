# libFuzzer targets (clang only): cmake -DAFMPC_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14.
# The library is instrumented for coverage (fuzzer-no-link) so the fuzzer sees its branches;
# combine with -DAFMPC_SANITIZE=ON for ASan + UBSan. scripts/ci-extra.sh builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "AFMPC_FUZZ needs clang (libFuzzer); got ${CMAKE_CXX_COMPILER_ID}")
endif()
target_compile_options(afmpc PRIVATE -fsanitize=fuzzer-no-link)
foreach(target fuzz_scenario fuzz_qp_reader fuzz_mpc_step)
  add_executable(afmpc_${target} ${target}.cpp)
  target_link_libraries(afmpc_${target} PRIVATE afmpc afmpc_warnings)
  target_compile_options(afmpc_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(afmpc_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(afmpc_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
