# Source style checks over the tree (label "style"; `ctest -LE style` leaves them out).
# style.function_length: no function in framework/, apps/ or plugins/ over 120 lines (issue 18),
# by Universal Ctags end lines; skipped, not passed, where universal-ctags is not installed.
add_test(NAME style.function_length
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/function_length.sh" "${PROJECT_SOURCE_DIR}" 120)
set_tests_properties(style.function_length PROPERTIES LABELS style SKIP_RETURN_CODE 77)
# style.include_layers: the rooms of framework/*/pipeline/ include one way, settings < stages <
# records < reports < runners | tools (issue 27, docs/architecture.md section 3); a file outside
# a room, or an include up the order or across runners/tools, fails naming file, line and include.
add_test(NAME style.include_layers
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/include_layers.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(style.include_layers PROPERTIES LABELS style)
