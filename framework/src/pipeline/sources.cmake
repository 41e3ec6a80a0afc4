# framework/src/pipeline: run folders, the dry run and the ablation runner (with its result
# files, summaries and pictures), the records and report of `orfield drive` (drive_report.cpp
# draws with OpenCV, found and linked by eval/sources.cmake), and the online loop of `orfield serve`.
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dry_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/experiment_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/synthetic_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluation_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/result_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_panels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_viz.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render_frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/selection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_stream.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sequence_alignment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_stages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/method_step.cpp
  ${CMAKE_CURRENT_LIST_DIR}/row_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/folder_lock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/config_hash.cpp
  ${CMAKE_CURRENT_LIST_DIR}/result_sink.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ablation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/slurm_jobs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robustness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drive_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drive.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drive_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/drive_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/provenance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serve_worker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serve_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serve_loop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serve.cpp
)

# run.json records the git revision of the source tree (provenance.cpp), read at configure time.
find_program(ORFIELD_GIT_EXECUTABLE git)
set(ORFIELD_SOURCE_REVISION unknown)
if(ORFIELD_GIT_EXECUTABLE)
  execute_process(COMMAND "${ORFIELD_GIT_EXECUTABLE}" -C "${PROJECT_SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE _orfield_rev OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _orfield_rev_rc ERROR_QUIET)
  if(_orfield_rev_rc EQUAL 0 AND _orfield_rev MATCHES "^[0-9a-f]+$")
    set(ORFIELD_SOURCE_REVISION "${_orfield_rev}")
  endif()
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/source_revision.hpp.in
               "${PROJECT_BINARY_DIR}/generated/private/source_revision.hpp" @ONLY)
target_include_directories(orfield_framework PRIVATE "${PROJECT_BINARY_DIR}/generated/private")
