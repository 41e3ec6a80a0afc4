# Installs the framework library, its headers, the CLI, the bundled plugins and the CMake package
# (orfieldConfig.cmake) that lets third parties write plugins with find_package(orfield).
include(CMakePackageConfigHelpers)

install(TARGETS orfield_framework EXPORT orfieldTargets
        LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin
        INCLUDES DESTINATION include)
# The learned field's library (the `deep` plugin and `orfield train` load it) and the shipped
# model beside it (orfield/learn/shipped_model.hpp).
install(TARGETS orfield_learn EXPORT orfieldTargets
        LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(DIRECTORY models/ DESTINATION share/orfield/models FILES_MATCHING PATTERN "*.pt"
        PATTERN "*.json")
install(DIRECTORY framework/include/orfield DESTINATION include)
install(FILES "${PROJECT_BINARY_DIR}/generated/include/orfield/version.hpp"
        DESTINATION include/orfield)
install(EXPORT orfieldTargets NAMESPACE orfield:: DESTINATION lib/cmake/orfield)

configure_package_config_file(cmake/orfieldConfig.cmake.in
  "${PROJECT_BINARY_DIR}/orfieldConfig.cmake" INSTALL_DESTINATION lib/cmake/orfield)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/orfieldConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/orfieldConfig.cmake"
              "${PROJECT_BINARY_DIR}/orfieldConfigVersion.cmake"
              cmake/OrfieldPlugin.cmake cmake/plugin_schema.cpp.in
        DESTINATION lib/cmake/orfield)
