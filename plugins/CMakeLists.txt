# Bundled plugins: plugins/template and one folder per plugin under plugins/<kind>/<name>/
# (fields, planners, drivers), each with its own CMakeLists.txt calling orfield_add_plugin().
# The templates (template: a planner, template_field, template_driver) are built and tested but
# not installed: they are there to be copied (docs/writing-a-plugin.md).

# orfield_add_plugin_test(<type> <source> DIR_MACRO <NAME> [NEEDS <type>...])
# The GoogleTest program <source> beside a bundled plugin: linked with the framework, <NAME>
# defined as the plugin's output directory (and ORFIELD_SHARED_DATA_DIR), the plugin folder's
# parent on the include path (shared test support), built after the plugin and the NEEDS ones.
function(orfield_add_plugin_test type source)
  cmake_parse_arguments(ARG "" "DIR_MACRO" "NEEDS;LINK" ${ARGN})
  if(NOT TARGET GTest::gtest_main)
    return()
  endif()
  get_filename_component(_name "${source}" NAME_WE)
  add_executable(${_name} "${source}")
  target_link_libraries(${_name} PRIVATE orfield::framework GTest::gtest_main ${ARG_LINK})
  target_include_directories(${_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/..")
  target_compile_definitions(${_name} PRIVATE
    ${ARG_DIR_MACRO}="$<TARGET_FILE_DIR:orfield_plugin_${type}>"
    ORFIELD_SHARED_DATA_DIR="${ORFIELD_SHARED_DATA_DIR}")
  add_dependencies(${_name} orfield_plugin_${type})
  foreach(_need IN LISTS ARG_NEEDS)
    add_dependencies(${_name} orfield_plugin_${_need})
  endforeach()
  orfield_set_warnings(${_name})
  orfield_reuse_test_pch(${_name})
  add_test(NAME ${_name} COMMAND ${_name})
endfunction()

set(ORFIELD_SKIP_PLUGIN_INSTALL ON)
add_subdirectory(template)
add_subdirectory(template_field)
add_subdirectory(template_driver)
unset(ORFIELD_SKIP_PLUGIN_INSTALL)
file(GLOB _orfield_plugin_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/fields/*/CMakeLists.txt"
     "${CMAKE_CURRENT_SOURCE_DIR}/planners/*/CMakeLists.txt"
     "${CMAKE_CURRENT_SOURCE_DIR}/drivers/*/CMakeLists.txt")
list(SORT _orfield_plugin_dirs)
foreach(_file IN LISTS _orfield_plugin_dirs)
  get_filename_component(_dir "${_file}" DIRECTORY)
  add_subdirectory("${_dir}")
endforeach()
