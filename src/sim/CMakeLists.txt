add_library(seamline_sim
  chessboard.cpp
  convex_solid.cpp
  scenes.cpp
  sensor_model.cpp
  simulator.cpp
  virtual_robot.cpp
)
target_link_libraries(seamline_sim
  PUBLIC seamline_core
  PRIVATE seamline_warnings OpenMP::OpenMP_CXX)
