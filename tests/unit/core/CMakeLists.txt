orfield_add_test(core_test SOURCES status_test.cpp grid_test.cpp or_field_test.cpp pose_test.cpp
                 path_test.cpp point_cloud_test.cpp)
# GCC 12 reports a false -Wmaybe-uninitialized inside std::variant<int, Status> here.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(status_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
