orfield_add_test(log_test SOURCES logging_test.cpp LINK ompl::ompl)
