orfield_add_test(eval_test SOURCES metrics_test.cpp category_test.cpp ground_truth_test.cpp)
