# OpenCV (calib3d) for the hand-eye closed forms and the chessboard; it stays
# inside the .cpp files: no public header of this library includes it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)

add_library(seamline_calib
  board_detection.cpp
  calibration_file.cpp
  hand_eye.cpp
  hand_eye_closed_forms.cpp
  hand_eye_io.cpp
  hand_eye_refine.cpp
  horn.cpp
  pose_math.cpp
)
target_include_directories(seamline_calib SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(seamline_calib
  PUBLIC seamline_core
  PRIVATE seamline_warnings yaml-cpp nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# Their own number formatting (fmt) overloads the others'; compiled on their own.
set_source_files_properties(hand_eye_io.cpp calibration_file.cpp hand_eye.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
