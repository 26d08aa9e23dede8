# The Cortex-M4F firmware test program (docs/embedded.md): configured with the toolchain file
# firmware/cortex-m4f.cmake and AFMPC_CORE_ONLY=ON AFMPC_SCALAR=float; scripts/embedded-test.sh
# builds and runs it under QEMU (mps2-an386).
add_executable(afmpc_firmware main.cpp startup.cpp heap.cpp semihosting.cpp)
target_include_directories(afmpc_firmware PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/data/embedded)
target_link_libraries(afmpc_firmware PRIVATE afmpc_core afmpc_warnings)
target_compile_options(afmpc_firmware PRIVATE -fsingle-precision-constant)
target_link_options(afmpc_firmware PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld
                    -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/afmpc_firmware.map -Wl,--cref)
set_target_properties(afmpc_firmware PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

# Per-file optimisation (docs/embedded.md "Optimisation"): scripts/embedded-test.sh builds the
# firmware MinSizeRel (-Os) for flash; the step's Eigen code (fixed-size products, which -Os
# leaves as calls) is compiled -O2.
set(AFMPC_FIRMWARE_FAST_SOURCES mpc/condenser.cpp mpc/mpc_controller.cpp fuzzy/fuzzy_model.cpp
    observer/disturbance_observer.cpp cascade/px4_cascade.cpp cascade/rate_pid.cpp cascade/attitude_p.cpp)
list(TRANSFORM AFMPC_FIRMWARE_FAST_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/ OUTPUT_VARIABLE fast_sources)
set_source_files_properties(${fast_sources} TARGET_DIRECTORY afmpc_core PROPERTIES COMPILE_OPTIONS -O2
                            SKIP_PRECOMPILE_HEADERS ON)  # the PCH is compiled -Os
