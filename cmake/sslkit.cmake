# Helpers shared by every CMakeLists in the tree, so modules stay one-liners.

# sslkit_module(NAME SOURCES... DEPS ...): a static library under lib/, target sslkit_NAME.
function(sslkit_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(sslkit_${name} STATIC ${M_SOURCES})
  target_include_directories(sslkit_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(sslkit_${name} PUBLIC ${M_DEPS} PRIVATE sslkit_warnings)
endfunction()

# sslkit_test(NAME SOURCES... DEPS ...): a GoogleTest binary; each TEST is one ctest entry.
include(GoogleTest)
function(sslkit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main GTest::gmock sslkit_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  # Test code itself needs no heavy optimisation (the libraries under test stay -O3);
  # -O1 cuts its compile time by about a third (measured: 9.5 s -> 6.2 s CPU for one test file).
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  target_compile_definitions(${name} PRIVATE
    SSLKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SSLKIT_BINARY_DIR="${CMAKE_BINARY_DIR}"
    SSLKIT_TOOLS_DIR="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${T_LABELS}" TIMEOUT 300)
endfunction()

# sslkit_tool(NAME SOURCES... DEPS ...): a tool binary, placed in build/bin.
function(sslkit_tool name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} sslkit_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()
