sslkit_test(test_plan SOURCES maxq_test.cpp freekick_test.cpp race_test.cpp skills_test.cpp defense_test.cpp controller_test.cpp
            tool_test.cpp anytime_test.cpp
            DEPS sslkit_plan sslkit_io)
add_dependencies(test_plan ssl-plan-freekick)
