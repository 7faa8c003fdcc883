# Cross build of the STM32F407 firmware (configured by firmware/CMakeLists.txt
# as an ExternalProject, or by hand:
#   cmake -S firmware/target -B build-arm -G Ninja \
#     --toolchain $PWD/firmware/cmake/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=Release).
# Two images, each as .elf/.bin/.hex with a size report at every build:
#   sslkit-fw      release image for the robot (stm32f407 HAL)
#   sslkit-fw-emu  QEMU netduinoplus2 image (emu HAL, semihosting exit)
cmake_minimum_required(VERSION 3.20)
project(sslkit_firmware C CXX)

if(NOT SSLKIT_SOURCE_DIR)
  get_filename_component(SSLKIT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
endif()
set(FW ${SSLKIT_SOURCE_DIR}/firmware)
if(NOT CMAKE_CROSSCOMPILING)
  message(FATAL_ERROR "firmware/target must be configured with --toolchain ${FW}/cmake/arm-none-eabi.cmake")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(FW_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Wdouble-promotion
    -Wold-style-cast -Wnull-dereference -Wimplicit-fallthrough)
# -O2 for the control maths; -g costs no flash (debug info stays in the ELF).
set(FW_OPT -O2 -g)

# The portable core and the radio codec: the very same sources the host tests use.
add_library(fw_core STATIC
  ${FW}/core/accel_limiter.cpp ${FW}/core/battery.cpp ${FW}/core/console.cpp
  ${FW}/core/kicker.cpp ${FW}/core/kinematics.cpp ${FW}/core/pid.cpp
  ${FW}/core/radio_link.cpp ${FW}/core/robot.cpp ${FW}/core/status.cpp ${FW}/core/text.cpp
  ${SSLKIT_SOURCE_DIR}/lib/radio/codec.cpp)
target_include_directories(fw_core PUBLIC ${FW} ${SSLKIT_SOURCE_DIR}/lib)
target_compile_options(fw_core PRIVATE ${FW_WARNINGS} ${FW_OPT})

# fw_image(NAME SOURCES... DEFINES... [BARS]): one linked image plus .bin/.hex and
# the size report; BARS (the release image) fails the build above 64 KiB flash /
# 16 KiB static RAM, or if a semihosting `bkpt 0xab` slipped into it.
function(fw_image name)
  cmake_parse_arguments(I "BARS" "" "SOURCES;DEFINES" ${ARGN})
  add_executable(${name} ${FW}/hal/startup.cpp ${I_SOURCES})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_compile_definitions(${name} PRIVATE ${I_DEFINES})
  target_compile_options(${name} PRIVATE ${FW_WARNINGS} ${FW_OPT})
  target_link_libraries(${name} PRIVATE fw_core)
  target_link_options(${name} PRIVATE -T${FW}/ld/stm32f407.ld -Wl,-Map=${name}.map
                      -Wl,--print-memory-usage -Wl,--no-warn-rwx-segments)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${FW}/ld/stm32f407.ld)
  set(bars 0)
  if(I_BARS)
    set(bars 1)
  endif()
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_OBJCOPY} -O binary $<TARGET_FILE:${name}> ${name}.bin
    COMMAND ${CMAKE_OBJCOPY} -O ihex $<TARGET_FILE:${name}> ${name}.hex
    VERBATIM)
  # The report runs at every build (not only after a relink), as asked.
  add_custom_target(${name}_size ALL
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DSIZE=${CMAKE_SIZE} -DOBJDUMP=${CMAKE_OBJDUMP}
            -DMAP=${CMAKE_CURRENT_BINARY_DIR}/${name}.map -DBARS=${bars}
            -P ${FW}/cmake/size_report.cmake
    DEPENDS ${name} VERBATIM)
endfunction()

fw_image(sslkit-fw-emu
  SOURCES ${FW}/app/main_emu.cpp ${FW}/hal/emu/hal_emu.cpp
  DEFINES SSLKIT_FW_EMU=1)
fw_image(sslkit-fw BARS
  SOURCES ${FW}/app/main_stm32.cpp ${FW}/hal/stm32f407/hal_stm32.cpp ${FW}/hal/stm32f407/nrf24.cpp
  DEFINES SSLKIT_FW_STM32=1)
