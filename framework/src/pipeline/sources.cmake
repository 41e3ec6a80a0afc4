# framework/src/pipeline: run folders, the dry run and the ablation runner (with its result
# files, summaries and pictures), and the records and report of `orfield drive` (drive_report.cpp
# draws with OpenCV, found and linked by eval/sources.cmake).
target_sources(orfield_framework PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/run_folder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dry_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/evaluation_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plugin_set.cpp
  ${CMAKE_CURRENT_LIST_DIR}/result_record.cpp
  ${CMAKE_CURRENT_LIST_DIR}/progress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/summary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_viz.cpp
  ${CMAKE_CURRENT_LIST_DIR}/selection.cpp
  ${CMAKE_CURRENT_LIST_DIR}/run_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_stream.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sequence_alignment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_stages.cpp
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
)
