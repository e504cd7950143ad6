add_library(seamline_seam
  color_mask.cpp
  path_file.cpp
  paths_file.cpp
  path_ordering.cpp
  seam_pipeline.cpp
  smoothing_spline.cpp
)
target_link_libraries(seamline_seam
  PUBLIC seamline_core
  PRIVATE seamline_warnings nlohmann_json::nlohmann_json)
