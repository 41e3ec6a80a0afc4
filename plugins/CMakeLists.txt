# Bundled plugins. Each folder is one plugin built with orfield_add_plugin().
add_subdirectory(template)
