# CMake toolchain file: Cortex-M4F (ARMv7E-M, single-precision FPU), bare metal, Debian's
# gcc-arm-none-eabi with newlib-nano (docs/embedded.md). Used by scripts/embedded-test.sh:
#   cmake -S . -B build/firmware -DCMAKE_TOOLCHAIN_FILE=firmware/cortex-m4f.cmake -DAFMPC_CORE_ONLY=ON -DAFMPC_SCALAR=float
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_AR arm-none-eabi-ar)
set(CMAKE_RANLIB arm-none-eabi-ranlib)
set(CMAKE_SIZE arm-none-eabi-size)
set(CMAKE_OBJCOPY arm-none-eabi-objcopy)
# try_compile links a static library (no startup code or linker script needed).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(AFMPC_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
# No exceptions, RTTI or thread-safe statics (there is one thread); each function and object in
# its own section so that the link keeps only what is called.
set(CMAKE_CXX_FLAGS_INIT
    "${AFMPC_CPU_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${AFMPC_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${AFMPC_CPU_FLAGS} --specs=nano.specs -nostartfiles -Wl,--gc-sections")

# Headers (Eigen) come from the host; libraries and programs only from the toolchain.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
