# Installs orfield into a temporary prefix and follows docs/writing-a-plugin.md literally for
# each template (plugins/template, template_field, template_driver): copy, the documented renames,
# a Release build against the installed package with find_package(orfield), the project's own
# test, and `orfield plugins check` of the renamed plugin with the installed CLI. Proves that a
# third party can write and check a plugin from the installed package and the guide alone.
add_test(NAME cmake_export.template_builds_and_loads_against_the_installed_package
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/run.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}/plugins")
set_tests_properties(cmake_export.template_builds_and_loads_against_the_installed_package
                     PROPERTIES TIMEOUT 900 ENVIRONMENT "ORFIELD_PLUGIN_PATH=")
