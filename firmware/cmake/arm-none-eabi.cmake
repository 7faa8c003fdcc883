# Toolchain file for Debian's arm-none-eabi GCC (gcc-arm-none-eabi 12.2.rel1,
# newlib-nano), target STM32F407 (Cortex-M4F, single-precision FPU, hard float).
# Pass it as an absolute path: cmake --toolchain /abs/firmware/cmake/arm-none-eabi.cmake
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(ARM_NONE_EABI_GCC arm-none-eabi-gcc REQUIRED)
find_program(ARM_NONE_EABI_GXX arm-none-eabi-g++ REQUIRED)
find_program(ARM_NONE_EABI_OBJCOPY arm-none-eabi-objcopy REQUIRED)
find_program(ARM_NONE_EABI_SIZE arm-none-eabi-size REQUIRED)
find_program(ARM_NONE_EABI_OBJDUMP arm-none-eabi-objdump REQUIRED)
set(CMAKE_C_COMPILER ${ARM_NONE_EABI_GCC})
set(CMAKE_CXX_COMPILER ${ARM_NONE_EABI_GXX})
set(CMAKE_ASM_COMPILER ${ARM_NONE_EABI_GCC})
set(CMAKE_OBJCOPY ${ARM_NONE_EABI_OBJCOPY} CACHE FILEPATH "" FORCE)
set(CMAKE_SIZE ${ARM_NONE_EABI_SIZE} CACHE FILEPATH "" FORCE)
set(CMAKE_OBJDUMP ${ARM_NONE_EABI_OBJDUMP} CACHE FILEPATH "" FORCE)

# Without this, CMake's compiler check links a test program and fails on
# newlib's missing _exit (FIRMWARE.md 4.2).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(SSLKIT_MCU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${SSLKIT_MCU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${SSLKIT_MCU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${SSLKIT_MCU_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

# Programs from the host, everything else only from the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
