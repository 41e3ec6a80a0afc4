# The OMPL variant of Field-RRT* links OMPL (the measurement behind the plugin's own tree).
orfield_find_ompl()
target_link_libraries(field_rrt_star_ompl_bench PRIVATE ompl::ompl)
