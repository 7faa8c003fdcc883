# Fuzzing (issue #2, item 9). Two ways to run the same targets (targets.cpp):
# - fuzz_driver: a seeded mutation driver built with the normal compiler; each
#   target runs for a few seconds as a ctest entry (Fuzz.<target>), so `make test`
#   fuzzes every reader briefly.
# - fuzz_<target>: libFuzzer binaries, only when configured with clang and
#   -DSSLKIT_LIBFUZZER=ON (scripts/fuzz.sh does that in its own build dir).
if(NOT TARGET sslkit_io)
  return()
endif()

add_library(sslkit_fuzz_targets STATIC targets.cpp)
target_include_directories(sslkit_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(sslkit_fuzz_targets PUBLIC sslkit_io sslkit_radio PRIVATE sslkit_warnings)

option(SSLKIT_LIBFUZZER "Build libFuzzer targets (needs clang)" OFF)
set(SSLKIT_FUZZ_SECONDS 2 CACHE STRING "Seconds per target for the fuzz ctest entries")

if(SSLKIT_LIBFUZZER)
  set(fuzz_names log_reader envelope_reader datagram_envelope datagram_vision datagram_vision_legacy
      datagram_referee datagram_tracked datagram_grsim_status datagram_sim_feedback radio_link)
  foreach(name ${fuzz_names})
    add_executable(fuzz_${name} libfuzzer_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE SSLKIT_FUZZ_TARGET="${name}")
    target_link_libraries(fuzz_${name} PRIVATE sslkit_fuzz_targets)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-bin)
  endforeach()
  add_custom_target(fuzzers DEPENDS fuzz_driver)
  foreach(name ${fuzz_names})
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
endif()

add_executable(fuzz_driver driver.cpp)
target_link_libraries(fuzz_driver PRIVATE sslkit_fuzz_targets sslkit_warnings)
set_target_properties(fuzz_driver PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

foreach(name log_reader envelope_reader datagram_envelope datagram_vision datagram_vision_legacy
        datagram_referee datagram_tracked datagram_grsim_status datagram_sim_feedback radio_link)
  add_test(NAME Fuzz.${name}
           COMMAND fuzz_driver ${name} --seconds ${SSLKIT_FUZZ_SECONDS} --seed 1
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(Fuzz.${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
endforeach()
