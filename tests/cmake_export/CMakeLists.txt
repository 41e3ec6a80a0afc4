# cmake_export
