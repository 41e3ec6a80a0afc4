# End-to-end checks of the installed-looking build tree: the CLI as a user runs it.
set(_cli "$<TARGET_FILE:orfield_cli>")
add_test(NAME cli.plugins_list_shows_template_with_library_path
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" plugins_list "${_cli}")
add_test(NAME cli.plugins_info_prints_schema_and_defaults
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" plugins_info "${_cli}")
add_test(NAME cli.config_validate_rejects_misspelled_key_with_its_path
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" validate_misspelled "${_cli}")
add_test(NAME cli.config_validate_rejects_a_repeated_key_naming_both_lines
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" validate_duplicate_key "${_cli}")
add_test(NAME cli.shipped_configs_validate
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" shipped_configs "${_cli}")
add_test(NAME cli.run_writes_a_run_folder
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" run "${_cli}")
add_test(NAME cli.help_shows_worked_examples
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" help "${_cli}")
add_test(NAME cli.ablate_writes_results_and_resumes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" ablate "${_cli}")
add_test(NAME cli.ablate_rejects_bad_input_with_clear_errors
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" ablate_bad_input "${_cli}")
add_test(NAME cli.drive_smoke_writes_the_report_and_resumes
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" drive_smoke "${_cli}")
set_tests_properties(cli.drive_smoke_writes_the_report_and_resumes PROPERTIES TIMEOUT 300)
add_test(NAME cli.run_folder_config_reruns_from_anywhere
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" rerun_from_anywhere "${_cli}")
set_tests_properties(cli.run_folder_config_reruns_from_anywhere PROPERTIES TIMEOUT 600)
add_test(NAME cli.rough_edges_exit_codes_suggestions_frames_examples
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" cli_rough_edges "${_cli}")
add_test(NAME cli.demo_covers_every_category
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" demo_categories "${_cli}")
add_test(NAME build.no_march_native_in_compile_commands
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh" no_march_native
                 "${PROJECT_BINARY_DIR}/compile_commands.json")
set_tests_properties(
  cli.plugins_list_shows_template_with_library_path cli.plugins_info_prints_schema_and_defaults
  cli.config_validate_rejects_misspelled_key_with_its_path cli.shipped_configs_validate
  cli.config_validate_rejects_a_repeated_key_naming_both_lines
  cli.run_writes_a_run_folder cli.help_shows_worked_examples build.no_march_native_in_compile_commands
  cli.ablate_writes_results_and_resumes cli.ablate_rejects_bad_input_with_clear_errors
  cli.drive_smoke_writes_the_report_and_resumes cli.run_folder_config_reruns_from_anywhere
  cli.rough_edges_exit_codes_suggestions_frames_examples cli.demo_covers_every_category
  PROPERTIES WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
# A one-node Slurm cluster on loopback (slurm_test.sh): skipped with the reason where Slurm
# cannot run (no slurm-wlm/munge, not root), which ORFIELD_REQUIRE_SLURM=1 makes a failure.
foreach(_case array_merge cancel_resume)
  add_test(NAME slurm.${_case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh" ${_case} "${_cli}")
  set_tests_properties(slurm.${_case} PROPERTIES LABELS integration TIMEOUT 240
                       SKIP_RETURN_CODE 77 WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                       ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
endforeach()
# main() catches every exception (issue 16 item 7): out of memory is exit 3 with a message, at
# every address-space limit that lets orfield's code start (oom_test.sh).
add_test(NAME cli.out_of_memory_is_a_message_and_exit_3_not_an_abort
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/oom_test.sh" "${_cli}")
set_tests_properties(cli.out_of_memory_is_a_message_and_exit_3_not_an_abort PROPERTIES
                     LABELS integration TIMEOUT 300 WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                     ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
# Chaos (issue 16): the demo ablation killed with kill -9 three times at random moments and
# resumed gives the rows of an uninterrupted run, each (frame, pair) once (chaos_test.sh).
add_test(NAME cli.ablate_killed_at_random_moments_resumes_to_the_same_rows
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/chaos_test.sh" "${_cli}")
set_tests_properties(cli.ablate_killed_at_random_moments_resumes_to_the_same_rows PROPERTIES
                     LABELS integration TIMEOUT 600 WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                     ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
# Issue 15 (a newcomer's first hour), items 4, 5 and 7: validate checks what the run will need,
# the dry run works on every shipped config, `orfield plugins check` (newcomer_*.sh).
foreach(_case missing_data sim_configs wrapper_ids plugin_checks)
  add_test(NAME newcomer.validate_${_case}
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/newcomer_validate_test.sh" ${_case} "${_cli}")
  set_tests_properties(newcomer.validate_${_case} PROPERTIES LABELS integration TIMEOUT 300
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
endforeach()
add_test(NAME newcomer.dry_run_every_shipped_config
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/newcomer_dry_run_test.sh" "${_cli}")
add_test(NAME newcomer.plugins_check_runs_the_conformance_checks
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/newcomer_plugins_test.sh" "${_cli}")
set_tests_properties(newcomer.dry_run_every_shipped_config
                     newcomer.plugins_check_runs_the_conformance_checks PROPERTIES
                     LABELS integration TIMEOUT 900 WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                     ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
# `orfield serve` on the sim driver in closed loop (serve_test.sh): a bounded run's records, SIGTERM
# mid-run (exit 130, a final stop), bad input.
foreach(_case closed_loop sigterm bad_input)
  add_test(NAME cli.serve_${_case} COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/serve_test.sh" ${_case} "${_cli}")
  set_tests_properties(cli.serve_${_case} PROPERTIES LABELS integration TIMEOUT 300
                       WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                       ENVIRONMENT "ORFIELD_PLUGIN_PATH=;ORFIELD_TEST_TIME_SCALE=${ORFIELD_TEST_TIME_SCALE}")
endforeach()
# Issue 15 item 6: report.html of a small ablation opens from its folder in headless Chromium
# (report_chromium_test.sh; exit 77 = skipped where chromium is absent).
add_test(NAME report.html_opens_in_headless_chromium_with_every_picture
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/report_chromium_test.sh" "${_cli}")
set_tests_properties(report.html_opens_in_headless_chromium_with_every_picture PROPERTIES
                     LABELS integration TIMEOUT 300 SKIP_RETURN_CODE 77
                     WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
# Issue 15 item 2: a run folder records what a planner profile sets and the ablate selection.
add_test(NAME cli.run_folder_records_profiles_and_selection
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run_folder_profile_test.sh" "${_cli}")
set_tests_properties(cli.run_folder_records_profiles_and_selection PROPERTIES LABELS integration
                     TIMEOUT 300 WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
