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

# The programs' sources are compiled in batches (CMake's unity build): the Qt, VTK,
# Eigen and CLI11 headers are parsed once a batch instead of once a file, which
# halves the cold build of the README's first command on 2 cores (docs/testing.md).
# OFF for quicker rebuilds of one file while editing.
option(SEAMLINE_UNITY_BUILD "Compile the programs' sources in batches" ON)
set(CMAKE_UNITY_BUILD ${SEAMLINE_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 12)
add_subdirectory(src)
set(CMAKE_UNITY_BUILD OFF)

if(SEAMLINE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(SEAMLINE_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

# Install: what the .deb holds (docs/install.md lists it).
install(TARGETS seamline seamline-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# default.yaml (the built-in defaults, commented) and the shipped profiles.
install(DIRECTORY config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seamline/config FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY data/samples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/seamline/samples)
install(FILES resources/seamline.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES resources/seamline.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES resources/seamline-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME seamline.xml)
install(FILES README.md docs/CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs FILES_MATCHING PATTERN "*.md" PATTERN "*.png"
        PATTERN "man" EXCLUDE)
# Man pages carry the version and are gzipped, as Debian ships them.
find_program(GZIP_PROGRAM gzip REQUIRED)
foreach(page seamline seamline-cli)
  configure_file(docs/man/${page}.1 ${PROJECT_BINARY_DIR}/man/${page}.1 @ONLY)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/man/${page}.1.gz
                     COMMAND ${GZIP_PROGRAM} -9nc ${PROJECT_BINARY_DIR}/man/${page}.1 > ${PROJECT_BINARY_DIR}/man/${page}.1.gz
                     DEPENDS ${PROJECT_BINARY_DIR}/man/${page}.1 VERBATIM)
  list(APPEND man_pages ${PROJECT_BINARY_DIR}/man/${page}.1.gz)
endforeach()
add_custom_target(seamline_man ALL DEPENDS ${man_pages})
install(FILES ${man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The .deb (cpack -G DEB in the build folder). Its Depends come from the shared
# libraries the programs link (dpkg-shlibdeps, from dpkg-dev, which build-essential
# brings), not from a hand-kept list; our own libraries are static.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME seamline)
set(CPACK_PACKAGE_VENDOR "Seamline")
set(CPACK_PACKAGE_CONTACT "Seamline maintainers <maintainers@seamline.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "weld seam workbench: finds weld seams in 3D captures and exports them for the robot")
set(CPACK_PACKAGE_DESCRIPTION "Seamline finds the weld seams of a workpiece in a point cloud from a depth camera (plane intersections, pipe-to-plate curves, colour-marked seams), lets the operator edit them in a 3D view and exports them in robot coordinates, with torch poses and robot programs. seamline is the Qt workbench, seamline-cli the same engine on the command line.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Qt loads its SVG image plugin at run time (the icons), so dpkg-shlibdeps cannot see it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt5svg5")
set(CPACK_STRIP_FILES ON)
include(CPack)
