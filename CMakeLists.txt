cmake_minimum_required(VERSION 3.20)
project(sslkit VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: tools are benchmarked and shipped as built here.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SSLKIT_WERROR "Treat warnings in project code as errors" OFF)
option(SSLKIT_SANITIZE "Build with ASan and UBSan" OFF)
option(SSLKIT_FIRMWARE "Cross-build the STM32F407 firmware when arm-none-eabi-g++ is found" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Protobuf REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# Warnings for project code only; generated protobuf code is compiled without them.
add_library(sslkit_warnings INTERFACE)
target_compile_options(sslkit_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(SSLKIT_WERROR)
  target_compile_options(sslkit_warnings INTERFACE -Werror)
endif()
if(SSLKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(SSLKIT_VERSION_STRING "${PROJECT_VERSION}")
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/sslkit/version.hpp @ONLY)

include(cmake/sslkit.cmake)

enable_testing()
add_subdirectory(proto)
add_subdirectory(lib)
add_subdirectory(tools)
add_subdirectory(tests)
add_subdirectory(fuzz)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
add_subdirectory(firmware)
