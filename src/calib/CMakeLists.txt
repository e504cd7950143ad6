add_library(seamline_calib
  calibration_file.cpp
  horn.cpp
)
target_link_libraries(seamline_calib
  PUBLIC seamline_core
  PRIVATE seamline_warnings yaml-cpp nlohmann_json::nlohmann_json)
