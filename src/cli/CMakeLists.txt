find_package(CLI11 REQUIRED)

add_executable(seamline-cli
  cmd_calibrate.cpp
  cmd_capture.cpp
  cmd_detect_edges.cpp
  cmd_extract_seam.cpp
  cmd_generate.cpp
  cmd_handeye.cpp
  cmd_merge.cpp
  cmd_poses.cpp
  main.cpp
  options.cpp
  run_progress.cpp
)
# Each command's file has its own Options and run() (unnamed namespaces), so the
# CLI is not compiled in batches; it is not part of the README's first command.
set_target_properties(seamline-cli PROPERTIES UNITY_BUILD OFF)
target_link_libraries(seamline-cli PRIVATE
  seamline_edges seamline_poses seamline_seam seamline_capture seamline_sim seamline_calib seamline_registration seamline_core seamline_warnings
  CLI11::CLI11)
