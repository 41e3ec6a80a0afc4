orfield_add_test(config_test SOURCES param_schema_test.cpp param_sets_test.cpp yaml_util_test.cpp
                 experiment_test.cpp)
