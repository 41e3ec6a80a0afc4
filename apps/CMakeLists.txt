add_subdirectory(orfield)
