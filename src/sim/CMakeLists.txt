add_library(seamline_sim
  chessboard.cpp
  convex_solid.cpp
  multi_view.cpp
  part_scenes.cpp
  round_shapes.cpp
  scene_cast.cpp
  scenes.cpp
  sensor_artefacts.cpp
  sensor_model.cpp
  simulator.cpp
  weld_features.cpp
  virtual_robot.cpp
)
target_link_libraries(seamline_sim
  PUBLIC seamline_core
  PRIVATE seamline_warnings OpenMP::OpenMP_CXX)
