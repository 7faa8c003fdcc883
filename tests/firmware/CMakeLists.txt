# Host unit tests of the firmware core (the same sources the cross build
# compiles), plus the QEMU emulation test when the firmware is cross-built.
sslkit_test(test_firmware
  SOURCES kinematics_test.cpp control_test.cpp kicker_test.cpp supervision_test.cpp
          robot_test.cpp console_test.cpp
  DEPS sslkit_fwcore)
target_compile_options(test_firmware PRIVATE -Wno-double-promotion)

# Emulation test: the emulation image on QEMU netduinoplus2, radio over USART2.
add_executable(fw_emu_harness emu_harness.cpp)
target_link_libraries(fw_emu_harness PRIVATE sslkit_fwcore sslkit_warnings nlohmann_json::nlohmann_json)
target_include_directories(fw_emu_harness PRIVATE ${PROJECT_SOURCE_DIR}/lib)
# tests/ is configured before firmware/, so find QEMU and name the image here
# (same path as firmware/CMakeLists.txt's SSLKIT_FW_BINARY_DIR).
find_program(SSLKIT_QEMU_ARM qemu-system-arm)
set(_emu_elf ${CMAKE_BINARY_DIR}/firmware-arm/sslkit-fw-emu.elf)
set(_qemu "")
if(SSLKIT_QEMU_ARM)
  set(_qemu ${SSLKIT_QEMU_ARM})
endif()
# The harness skips (exit 77, with the reason) when QEMU or the image is missing.
add_test(NAME firmware_emu_harness
  COMMAND fw_emu_harness --qemu "${_qemu}" --elf ${_emu_elf} --workdir ${CMAKE_CURRENT_BINARY_DIR}/emu)
set_tests_properties(firmware_emu_harness PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS firmware)
# The same image driven by the real ssl-radio over a pty (skips if not built).
add_test(NAME firmware_emu_ssl_radio
  COMMAND fw_emu_harness --qemu "${_qemu}" --elf ${_emu_elf} --workdir ${CMAKE_CURRENT_BINARY_DIR}/emu-radio
          --ssl-radio ${CMAKE_BINARY_DIR}/bin/ssl-radio)
set_tests_properties(firmware_emu_ssl_radio PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 90 LABELS firmware)
