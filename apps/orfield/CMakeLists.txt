# The `orfield` CLI: one file per subcommand, each registering itself (command.hpp). No
# algorithm lives here: subcommands parse options, call the framework and print.
file(GLOB _orfield_cli_commands CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp")
add_executable(orfield_cli main.cpp command.cpp ${_orfield_cli_commands})
set_target_properties(orfield_cli PROPERTIES
  OUTPUT_NAME orfield
  BUILD_RPATH "$ORIGIN/../lib"
  INSTALL_RPATH "$ORIGIN/../lib")
target_link_libraries(orfield_cli PRIVATE orfield::framework orfield::learn CLI11::CLI11)
orfield_set_warnings(orfield_cli)
install(TARGETS orfield_cli RUNTIME DESTINATION bin)
# jemalloc as the CLI's allocator: LibTorch's CPU kernels allocate and free large buffers on
# every call, and glibc's malloc returns them to the kernel each time (docs/deep-field.md has
# the measurement). Plugins loaded by the CLI use it too.
find_library(ORFIELD_JEMALLOC jemalloc)
option(ORFIELD_LINK_JEMALLOC "Link the CLI with jemalloc when it is installed" ON)
if(ORFIELD_JEMALLOC AND ORFIELD_LINK_JEMALLOC)
  target_link_libraries(orfield_cli PRIVATE ${ORFIELD_JEMALLOC})
endif()
# `make demo` builds the CLI, and with it liborfield and liborfield_learn, through orfield_runtime.
orfield_register_runtime(orfield_cli)
