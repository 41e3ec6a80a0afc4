# Compiler settings shared by every orfield target (framework, plugins, apps, tests).
# Never tune for the build CPU (-march=<native>): plugins and host must agree on Eigen's alignment ABI (see
# docs/architecture.md, "Plugin ABI").

find_program(ORFIELD_CCACHE ccache)
if(ORFIELD_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ORFIELD_CCACHE}" CACHE STRING "Compiler launcher")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Applies orfield's warning set to one target.
function(orfield_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
  if(ORFIELD_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
