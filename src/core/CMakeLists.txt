add_library(seamline_core
  atomic_file.cpp
  build_info.cpp
  cloud_checks.cpp
  cloud_io.cpp
  cloud_loading.cpp
  config.cpp
  heap_setup.cpp
  image_file.cpp
  lines_file.cpp
  oriented_path.cpp
  output_set.cpp
  pcd_reader.cpp
  ply_reader.cpp
  progress.cpp
  text_rows.cpp
)
target_include_directories(seamline_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# seamline_build_config.h, written by src/CMakeLists.txt once the optional backends are known.
target_include_directories(seamline_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
# libpng and libjpeg for the recordings' and the board photographs' images
# (core/image_file.h says why not OpenCV's imgcodecs).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
target_link_libraries(seamline_core
  PUBLIC Eigen3::Eigen
  PRIVATE seamline_warnings yaml-cpp PNG::PNG JPEG::JPEG)
# Its header reader has the PCD reader's helper names; compiled on its own.
set_source_files_properties(ply_reader.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
