add_library(seamline_edges
  corners.cpp
  cylinders.cpp
  cylinder_curves.cpp
  cloud_scale.cpp
  compact_indices.cpp
  edge_pipeline.cpp
  edge_report.cpp
  intersection_lines.cpp
  joint_classify.cpp
  line_identity.cpp
  passthrough.cpp
  plane_extraction.cpp
  plane_steps.cpp
  plane_merge.cpp
  plane_model.cpp
  plate_joints.cpp
  plate_split.cpp
  point_assignment.cpp
  root_fill.cpp
  view_artefacts.cpp
  voxel_grid.cpp
  voxel_numbering.cpp
)
target_link_libraries(seamline_edges
  PUBLIC seamline_core
  PRIVATE seamline_warnings nlohmann_json::nlohmann_json
  PUBLIC OpenMP::OpenMP_CXX)
