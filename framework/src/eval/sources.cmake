# framework/src/eval: metrics, ground truth and categories of the evaluation harness.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/metrics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/category.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ground_truth.cpp
)
