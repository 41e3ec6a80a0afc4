# The `segmentation` planner (see README.md): the paper's segmentation baseline Se.
orfield_add_plugin(segmentation SOURCES segmentation_planner.cpp SCHEMA schema.yaml)

orfield_add_plugin_test(segmentation segmentation_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR)
