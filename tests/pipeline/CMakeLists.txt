# Tests that run the real tool binaries. Each tool target is a dependency so the
# binaries are built before these tests run.
sslkit_test(test_pipeline_cli SOURCES cli_test.cpp run_tool.cpp DEPS sslkit_core)
add_dependencies(test_pipeline_cli ssl-vision-fuse ssl-plan-freekick ssl-radio ssl-logcut ssl-evaluate)
sslkit_test(test_pipeline_logcut SOURCES logcut_test.cpp run_tool.cpp DEPS sslkit_logcut)
add_dependencies(test_pipeline_logcut ssl-logcut)
sslkit_test(test_pipeline_generate SOURCES generate_test.cpp run_tool.cpp DEPS sslkit_io)
add_dependencies(test_pipeline_generate ssl-evaluate)
sslkit_test(test_pipeline_live_kick SOURCES live_kick_test.cpp DEPS sslkit_core)
add_dependencies(test_pipeline_live_kick ssl-vision-fuse ssl-plan-freekick ssl-radio ssl-evaluate)
sslkit_test(test_pipeline_trace SOURCES trace_test.cpp run_tool.cpp DEPS sslkit_core)
add_dependencies(test_pipeline_trace ssl-evaluate)
sslkit_test(test_pipeline_learn_routines SOURCES learn_routines_test.cpp run_tool.cpp DEPS sslkit_core)
add_dependencies(test_pipeline_learn_routines ssl-evaluate)
