# Torch poses and robot programs: Eigen and core only, so the GUI and the CLI can
# both link it without pulling in PCL or Qt; the clearance check's k-d tree is
# nanoflann's (header only, kept out of the public headers).
find_package(nanoflann REQUIRED)
add_library(seamline_poses
  csv_poses.cpp
  program_files.cpp
  poses_file.cpp
  program_text.cpp
  rapid_program.cpp
  robot_programs.cpp
  rotations.cpp
  torch_clearance.cpp
  torch_poses.cpp
  urscript_program.cpp
)
target_link_libraries(seamline_poses
  PUBLIC seamline_core
  PRIVATE seamline_warnings nanoflann::nanoflann)
# Its k-d tree types live in an unnamed namespace and are members of a public class:
# fine in its own file, a -Wsubobject-linkage warning inside a batch.
set_source_files_properties(torch_clearance.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
