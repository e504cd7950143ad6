add_library(seamline_edit
  line_edit.cpp
  line_ops.cpp
  line_set.cpp
  feature_snap.cpp
  path_ops.cpp
)
target_link_libraries(seamline_edit
  PUBLIC seamline_edges seamline_seam seamline_core
  PRIVATE seamline_warnings)
