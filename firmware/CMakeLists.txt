# Firmware, host side (this directory is add_subdirectory()'d by the top level).
#  - sslkit_fwcore: the portable core + the shared radio codec, compiled for the
#    host with the firmware's restrictions (C++17, no exceptions, no RTTI) and
#    unit-tested in tests/firmware/.
#  - `firmware`: the cross build (firmware/target/, its own CMake project with
#    cmake/arm-none-eabi.cmake) as an ExternalProject when arm-none-eabi-g++ is
#    found and SSLKIT_FIRMWARE is ON; otherwise a target that says why not.

set(SSLKIT_FW_CORE_SOURCES
  core/accel_limiter.cpp core/battery.cpp core/console.cpp core/kicker.cpp
  core/kinematics.cpp core/pid.cpp core/radio_link.cpp core/robot.cpp core/status.cpp
  core/text.cpp
  ${PROJECT_SOURCE_DIR}/lib/radio/codec.cpp)
add_library(sslkit_fwcore STATIC ${SSLKIT_FW_CORE_SOURCES})
target_include_directories(sslkit_fwcore PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/lib)
target_compile_options(sslkit_fwcore PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(sslkit_fwcore PRIVATE sslkit_warnings)
set_target_properties(sslkit_fwcore PROPERTIES CXX_STANDARD 17)

# tests/firmware/CMakeLists.txt names the emulation image at this path too.
set(SSLKIT_FW_BINARY_DIR ${CMAKE_BINARY_DIR}/firmware-arm)
find_program(SSLKIT_ARM_GXX arm-none-eabi-g++)

if(SSLKIT_FIRMWARE AND SSLKIT_ARM_GXX)
  include(ExternalProject)
  # BUILD_ALWAYS: the inner Ninja decides what is stale (0.1 s when nothing is),
  # and the size report is printed on every build.
  ExternalProject_Add(firmware_cross
    SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/target
    BINARY_DIR ${SSLKIT_FW_BINARY_DIR}
    CMAKE_GENERATOR ${CMAKE_GENERATOR}
    CMAKE_ARGS
      --toolchain ${CMAKE_CURRENT_SOURCE_DIR}/cmake/arm-none-eabi.cmake
      -DCMAKE_BUILD_TYPE=Release
      -DSSLKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    USES_TERMINAL_BUILD ON)
  add_custom_target(firmware ALL DEPENDS firmware_cross)
else()
  if(NOT SSLKIT_FIRMWARE)
    set(_why "SSLKIT_FIRMWARE is OFF")
  else()
    set(_why "arm-none-eabi-g++ not found (scripts/setup.sh installs gcc-arm-none-eabi)")
  endif()
  add_custom_target(firmware COMMAND ${CMAKE_COMMAND} -E echo "firmware: skipped: ${_why}")
  message(STATUS "firmware: cross build skipped: ${_why}")
endif()
