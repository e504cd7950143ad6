# Several captures of one part in one frame: the robot's flange poses and the
# hand-eye transform, refined by our own point-to-plane ICP (no PCL in the
# programs; tests/registration compares it with PCL's on the same data).
add_library(seamline_registration
  icp.cpp
  merge_report.cpp
  merge_views.cpp
  surface_samples.cpp
)
target_link_libraries(seamline_registration
  PUBLIC seamline_core
  PRIVATE seamline_warnings nlohmann_json::nlohmann_json)
