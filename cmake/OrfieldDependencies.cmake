# Finds the Debian-packaged dependencies that the framework needs and wraps the ones that do not
# ship usable CMake targets. Heavy optional dependencies (PCL, OpenCV, Ceres, Embree, LibTorch)
# are found where they are used, through the helpers below, so that a target only pays for what
# it includes.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

# OMPL 1.5.2 (Debian 12) exports only OMPL_INCLUDE_DIRS / OMPL_LIBRARIES: wrap them in an
# imported target so that consumers link ompl::ompl like any other dependency.
macro(orfield_find_ompl)
  if(NOT TARGET ompl::ompl)
    find_package(ompl 1.5 REQUIRED)
    add_library(ompl::ompl INTERFACE IMPORTED GLOBAL)
    set_target_properties(ompl::ompl PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
  endif()
endmacro()
orfield_find_ompl()

# PCL's exported targets and PCL_DEFINITIONS carry compiler flags such as -march=<native>, which
# would give the consumer a different Eigen alignment ABI than the host. orfield::pcl exposes
# PCL's include directories and libraries with every exported compile option removed.
macro(orfield_find_pcl)
  if(NOT TARGET orfield::pcl)
    # PCL's optional VTK/OpenNI lookups drag in MPI and Qt and fail on a plain Debian install;
    # orfield needs none of PCL's visualisation or device I/O.
    set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
    set(CMAKE_DISABLE_FIND_PACKAGE_OpenNI ON)
    set(CMAKE_DISABLE_FIND_PACKAGE_OpenNI2 ON)
    find_package(PCL 1.12 REQUIRED COMPONENTS common filters segmentation sample_consensus search
                 kdtree)
    foreach(_lib IN LISTS PCL_LIBRARIES)
      if(TARGET ${_lib})
        get_target_property(_imported ${_lib} IMPORTED)
        if(_imported)
          set_property(TARGET ${_lib} PROPERTY INTERFACE_COMPILE_OPTIONS "")
          set_property(TARGET ${_lib} PROPERTY INTERFACE_COMPILE_DEFINITIONS "")
        endif()
      endif()
    endforeach()
    add_library(orfield::pcl INTERFACE IMPORTED GLOBAL)
    set_target_properties(orfield::pcl PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${PCL_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "${PCL_LIBRARIES}")
  endif()
endmacro()
