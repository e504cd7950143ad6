cmake_minimum_required(VERSION 3.20)
# C is needed because Debian's VTK config (pulled in by PCL) exports VTK::mpi.
project(Seamline VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SEAMLINE_BUILD_TESTS "Build the tests and benchmarks" ON)
# The `fuzz` preset: clang, libFuzzer with ASan and UBSan, only the fuzz targets
# of tests/fuzz (docs/testing.md).
option(SEAMLINE_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(SEAMLINE_REAL_SCANS "${CMAKE_SOURCE_DIR}/../shared/real-scans" CACHE PATH
    "Folder of real captures; the evaluation test is registered only when it exists")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source folder in ccache's keys: CI builds a fresh clone
  # in a new folder every time, and absolute paths would make every object a miss.
  set(launcher "${CMAKE_COMMAND}" -E env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

if(SEAMLINE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SEAMLINE_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  # Coverage for libFuzzer in our code; ASan and UBSan everywhere, UB is fatal.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's VTK exports VTK::mpi; MPI must be known before VTK is loaded.
find_package(MPI COMPONENTS C)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)

# Warnings for our code only; third-party headers come in as SYSTEM includes.
add_library(seamline_warnings INTERFACE)
target_compile_options(seamline_warnings INTERFACE -Wall -Wextra)

# Install layout (bin, share, share/man, share/doc) as Debian expects it; the doc
# folder is named after the package (GNUInstallDirs would use the project's "Seamline").
set(CMAKE_INSTALL_DOCDIR "share/doc/seamline" CACHE PATH "Documentation folder (DATAROOTDIR/doc/seamline)")
include(GNUInstallDirs)

add_subdirectory(src)

if(SEAMLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(SEAMLINE_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
