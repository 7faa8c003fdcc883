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
sslkit_bench(bench_sim SOURCES sim_bench.cpp DEPS sslkit_sim sslkit_model)
# ssl-radio: encode + send per cycle (bench_radio) and the command-in -> frame-out latency over a
# pty with the real binary (radio_latency; not bench_*: it runs for ~10 s).
sslkit_bench(bench_radio SOURCES radio_bench.cpp DEPS sslkit_radio sslkit_io util)
add_executable(radio_latency radio_latency.cpp)
target_link_libraries(radio_latency PRIVATE sslkit_radio sslkit_io util sslkit_warnings)
target_compile_definitions(radio_latency PRIVATE SSLKIT_TOOLS_DIR="${CMAKE_BINARY_DIR}/bin")
add_dependencies(radio_latency ssl-radio)
# lib/io: log record reading, envelope JSON / binary conversion, each with a baseline.
sslkit_bench(bench_io SOURCES io_bench.cpp DEPS sslkit_io)
sslkit_bench(bench_logcut SOURCES logcut_bench.cpp DEPS sslkit_logcut)
# ssl-vision-fuse: camera frames per second and per-frame latency through lib/vision.
sslkit_bench(bench_vision SOURCES vision_bench.cpp DEPS sslkit_vision sslkit_sim)
sslkit_bench(bench_plan SOURCES plan_bench.cpp DEPS sslkit_plan)
target_compile_definitions(bench_plan PRIVATE SSLKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_plan PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # the tests' scenarios
# ssl-evaluate run: free kicks per second (fast mode, built-in opponents, 1 vs 2 threads).
sslkit_bench(bench_eval SOURCES eval_bench.cpp DEPS sslkit_eval)
