# Benchmarks (Google Benchmark, Release): `make bench` runs every bench_* here.
# One line per area: add_executable(bench_<area> <area>_bench.cpp) + its libs.
function(sslkit_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark benchmark::benchmark_main sslkit_warnings)
endfunction()
