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

# The linker: gold (binutils, always installed) by default; it links liborfield and the test
# programs several times faster than the default BFD ld (docs/building.md). ORFIELD_LINKER=bfd
# keeps the default, =lld uses LLVM's (package lld). Code generation does not depend on it. The
# asan and fuzz presets keep bfd: gold warns on every libFuzzer/ASan link of clang's runtime
# ("Cannot export local symbol __asan_check_..."), and the sanitizer runtimes are tested with bfd.
set(ORFIELD_LINKER "gold" CACHE STRING "Linker for every orfield target: gold, lld or bfd")
set_property(CACHE ORFIELD_LINKER PROPERTY STRINGS gold lld bfd)
if(NOT ORFIELD_LINKER STREQUAL "bfd")
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=${ORFIELD_LINKER}" ORFIELD_HAVE_LD_${ORFIELD_LINKER})
  if(ORFIELD_HAVE_LD_${ORFIELD_LINKER})
    add_link_options("-fuse-ld=${ORFIELD_LINKER}")
  else()
    message(STATUS "orfield: -fuse-ld=${ORFIELD_LINKER} does not work here; the default linker")
  endif()
endif()

# Precompiled headers for the test programs (ORFIELD_PCH, tests/pch/CMakeLists.txt): build
# structure only. Not used for liborfield, liborfield_learn, the plugins or the CLI: with GCC 12
# a precompiled header changes some inlining decisions (docs/building.md), and the code that runs
# must stay the code of the plain -O2 build.
option(ORFIELD_PCH "Precompile GoogleTest's and the common headers for the test programs" ON)

# The standard and third-party headers that most test sources include (directly or through
# orfield's public headers): parsed once for all test programs instead of once per file.
set(ORFIELD_PCH_HEADERS
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <functional> <map> <memory> <optional>
  <sstream> <string> <vector> <Eigen/Core> <yaml-cpp/yaml.h> <spdlog/logger.h>)

# orfield_reuse_test_pch(<target>): compiles the test program <target> with the precompiled
# header of orfield_test_pch (tests/pch/CMakeLists.txt).
function(orfield_reuse_test_pch target)
  if(ORFIELD_PCH AND TARGET orfield_test_pch)
    target_precompile_headers(${target} REUSE_FROM orfield_test_pch)
  endif()
endfunction()
