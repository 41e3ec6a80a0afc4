# The `end_to_end` planner (En., see README.md): links orfield::learn (LibTorch).
orfield_add_plugin(end_to_end SOURCES end_to_end_planner.cpp SCHEMA schema.yaml LINK orfield::learn)

orfield_add_plugin_test(end_to_end end_to_end_planner_test.cpp DIR_MACRO PLANNER_PLUGIN_DIR
                        LINK orfield::learn)
