# Benchmarks (Google Benchmark, Release): `make bench` runs every bench_* here.
# One line per area: add_executable(bench_<area> <area>_bench.cpp) + its libs.
function(sslkit_bench name)
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark benchmark::benchmark_main sslkit_warnings)
endfunction()
# ssl-logcut: the log generator for scripts/bench-logcut.sh and the engine micro-benchmarks.
add_executable(logcut_gen logcut_bench_gen.cpp)  # not bench_*: scripts/bench.sh runs those
target_link_libraries(logcut_gen PRIVATE sslkit_io sslkit_warnings)
