# Bundled plugins: plugins/template and one folder per plugin under plugins/<kind>/<name>/
# (fields, planners, drivers), each with its own CMakeLists.txt calling orfield_add_plugin().
# The template is built and tested but not installed: it is there to be copied.
set(ORFIELD_SKIP_PLUGIN_INSTALL ON)
add_subdirectory(template)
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
