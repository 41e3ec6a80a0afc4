# Installs orfield into a temporary prefix, builds plugins/template against it as an outside
# project with find_package(orfield), runs that project's test, and loads the plugin with the
# installed CLI. Proves that a third party can write a plugin from the installed package alone.
add_test(NAME cmake_export.template_builds_and_loads_against_the_installed_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}/plugins/template")
set_tests_properties(cmake_export.template_builds_and_loads_against_the_installed_package
                     PROPERTIES TIMEOUT 900 ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
