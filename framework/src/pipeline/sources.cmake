# framework/src/pipeline: the runners of orfield (ablate, robustness, drive, serve) and their
# tools, in rooms with one job each whose includes point one way (docs/architecture.md, section 3;
# tests/style/include_layers.sh): settings < stages < records < reports < runners | tools.
target_sources(orfield_framework PRIVATE
  # settings/: the typed evaluation: and drive: sections, the run selection (--only, --frames,
  #   --shard)
  ${CMAKE_CURRENT_LIST_DIR}/settings/selection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings/evaluation_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/settings/drive_settings.cpp
  # stages/: experiment and driver to frames and one outcome per method, writing nothing
  ${CMAKE_CURRENT_LIST_DIR}/stages/plugin_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages/run_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages/frame_stream.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages/sequence_alignment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages/frame_stages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages/method_step.cpp
  # records/: the run folder and what it holds: lock, run.json and provenance, config hashes, the
  #   rows (scored, appended, resumed) and the drive records
  ${CMAKE_CURRENT_LIST_DIR}/records/run_folder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/folder_lock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/config_hash.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/provenance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/run_info.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/result_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/row_evaluation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/record_log.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/result_sink.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/drive_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/records/serve_record.cpp
  # reports/: records to md/tex/html/png: summaries, run report, run and frame pictures, drive
  #   report (drive_report.cpp draws with OpenCV, found and linked by eval/sources.cmake)
  ${CMAKE_CURRENT_LIST_DIR}/reports/method_style.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/run_report.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/frame_panels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/run_viz.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/render_frame.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reports/drive_report.cpp
  # runners/: which frames, when to stop, where the rows go: ablate, merge, robustness, drive, serve
  ${CMAKE_CURRENT_LIST_DIR}/runners/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/ablation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/robustness.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/drive.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/serve_worker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/serve_loop.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runners/serve.cpp
  # tools/: the dry run, the experiment and plugin checks, the Slurm job writer
  ${CMAKE_CURRENT_LIST_DIR}/tools/synthetic_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/experiment_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/dry_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/plugin_check.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tools/slurm_jobs.cpp
)

# run.json records the git revision of the source tree (records/provenance.cpp), read at configure
# time.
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
configure_file(${CMAKE_CURRENT_LIST_DIR}/records/source_revision.hpp.in
               "${PROJECT_BINARY_DIR}/generated/private/source_revision.hpp" @ONLY)
target_include_directories(orfield_framework PRIVATE "${PROJECT_BINARY_DIR}/generated/private")
