find_package(GTest REQUIRED)
# PCL only for the tests and benchmarks (the reference loop, PCD cross-checks): the
# programs read and write clouds with their own readers.
find_package(PCL 1.12 REQUIRED COMPONENTS common io sample_consensus segmentation filters kdtree search registration)
# PCL's include dirs are added as SYSTEM so its warnings do not hide ours.
add_library(seamline_pcl INTERFACE)
target_include_directories(seamline_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
target_link_libraries(seamline_pcl INTERFACE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
target_compile_definitions(seamline_pcl INTERFACE ${PCL_DEFINITIONS})
include(GoogleTest)

add_library(seamline_test_support STATIC support/seam_match.cpp support/param_perturb.cpp support/program_readers.cpp
            support/oni_writer.cpp)
target_include_directories(seamline_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seamline_test_support PUBLIC seamline_edges seamline_seam seamline_sim seamline_core)

# One gtest executable per module; each test case becomes a ctest test.
function(seamline_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE seamline_test_support seamline_edges seamline_sim seamline_calib
                        seamline_core seamline_warnings seamline_pcl GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SEAMLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEAMLINE_CLI="$<TARGET_FILE:seamline-cli>")
  # Labelled by the binary, so a preset can pick suites (asan-core: docs/testing.md).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${name})
endfunction()

# The layering of src/ from its include lines (docs/architecture.md): light, no
# project library, so it runs in every build.
add_executable(test_layering architecture/test_layering.cpp)
target_link_libraries(test_layering PRIVATE seamline_warnings GTest::gtest_main)
target_compile_definitions(test_layering PRIVATE SEAMLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_layering DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120 LABELS test_layering)
# The code as .clang-format formats it (clang-format 14, from install-deps.sh).
find_program(SEAMLINE_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(SEAMLINE_CLANG_FORMAT)
  add_test(NAME style.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${SEAMLINE_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_format.cmake)
  set_tests_properties(style.clang_format PROPERTIES TIMEOUT 120 LABELS test_layering)
else()
  message(STATUS "clang-format not found: style.clang_format is not registered (scripts/install-deps.sh installs it)")
endif()

seamline_add_test(test_core core/test_cloud_io.cpp core/test_lines_file.cpp core/test_config.cpp core/test_heap_setup.cpp
                  core/test_atomic_file.cpp core/test_output_set.cpp core/test_progress.cpp core/test_viewpoint_fields.cpp
                  core/test_image_file.cpp)
# OpenCV's imgcodecs, which the programs no longer link, is the reference for core/image_file.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
target_include_directories(test_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
find_package(PNG REQUIRED)
target_link_libraries(test_core PRIVATE ${OpenCV_LIBS} PNG::PNG)
seamline_add_test(test_sim sim/test_simulator.cpp sim/test_real_parts.cpp sim/test_sensor_artefacts.cpp)
seamline_add_test(test_edges edges/test_plane_extraction.cpp edges/test_intersection_lines.cpp
                  edges/test_edge_accuracy.cpp edges/test_edge_rerun.cpp edges/test_cloud_scale.cpp
                  edges/test_world_frame.cpp edges/test_cylinders.cpp edges/test_real_parts.cpp
                  edges/test_voxel_grid.cpp edges/test_voxel_numbering.cpp edges/test_view_artefacts.cpp
                  edges/test_plane_steps.cpp edges/test_plane_model.cpp)
seamline_add_test(test_registration registration/test_merge.cpp registration/test_icp_vs_pcl.cpp)
# PCL's ICP is the reference for ours (registration/pcl_icp.h). GCC 12 warns about
# Eigen's SSE loads inlined from PCL's registration headers (-Warray-bounds, a false
# positive in third-party code: not ours to fix).
set_source_files_properties(registration/test_icp_vs_pcl.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
target_link_libraries(test_registration PRIVATE seamline_registration ${PCL_REGISTRATION_LIBRARIES} ${PCL_KDTREE_LIBRARIES}
                      ${PCL_SEARCH_LIBRARIES})
seamline_add_test(test_calib calib/test_horn.cpp calib/test_hand_eye.cpp calib/test_board_detection.cpp)
seamline_add_test(test_edit edit/test_line_ops.cpp edit/test_path_ops.cpp edit/test_feature_snap.cpp)
target_link_libraries(test_edit PRIVATE seamline_edit)
seamline_add_test(test_seam seam/test_seam.cpp seam/test_seam_rerun.cpp seam/test_paths_file.cpp)
target_link_libraries(test_seam PRIVATE seamline_seam)
# OpenCV defines the HSV thresholds: the test compares our conversion with it.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
target_include_directories(test_seam SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_seam PRIVATE ${OpenCV_LIBS})
seamline_add_test(test_capture capture/test_capture.cpp capture/test_openni2.cpp)
target_link_libraries(test_capture PRIVATE seamline_capture)
# The library's SEAMLINE_HAVE_REALSENSE is private to it; the test states what
# CMake found, to check against what the library reports at run time.
find_package(realsense2 QUIET)
target_compile_definitions(test_capture PRIVATE SEAMLINE_TEST_HAVE_REALSENSE=$<BOOL:${realsense2_FOUND}>)
# The OpenNI2 tests record with openni::Recorder and read the file's frame count.
target_include_directories(test_capture SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIR})
target_link_libraries(test_capture PRIVATE ${OPENNI2_LIBRARY})
# The Kinect v1 backend against libfreenect's fakenect player (libfreenect0.5
# ships it in its own folder): LD_LIBRARY_PATH puts it in the library's place.
find_path(FAKENECT_DIR libfreenect.so.0.5 PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/fakenect /usr/lib/fakenect
          NO_DEFAULT_PATH)
if(TARGET PkgConfig::FREENECT AND FAKENECT_DIR)
  add_executable(test_freenect capture/test_freenect.cpp)
  target_link_libraries(test_freenect PRIVATE seamline_test_support seamline_capture seamline_edges seamline_sim
                        seamline_core seamline_warnings GTest::gtest_main)
  gtest_discover_tests(test_freenect DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 ENVIRONMENT "LD_LIBRARY_PATH=${FAKENECT_DIR}")
else()
  message(STATUS "libfreenect or its fakenect player not found: test_freenect is not built")
endif()
seamline_add_test(test_poses poses/test_torch_poses.cpp poses/test_rotations.cpp poses/test_programs.cpp
                  poses/test_seam_settings.cpp poses/test_torch_clearance.cpp)
target_link_libraries(test_poses PRIVATE seamline_poses seamline_seam)
seamline_add_test(test_e2e e2e/test_cli.cpp e2e/test_cli_synopsis.cpp e2e/test_cli_parts.cpp e2e/test_cli_poses.cpp e2e/test_cli_capture.cpp
                  e2e/test_catalogue.cpp e2e/test_interrupt.cpp e2e/test_cli_handeye.cpp e2e/test_cli_merge.cpp)
target_link_libraries(test_e2e PRIVATE seamline_poses nlohmann_json::nlohmann_json util)  # util: forkpty
add_dependencies(test_e2e seamline-cli)
target_link_libraries(test_e2e PRIVATE seamline_capture)  # --version against the backends built
# The hand-eye tests write the simulated chessboard images as PNG files.
target_include_directories(test_e2e SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(test_e2e PRIVATE ${OpenCV_LIBS})

# The .deb: cpack, its contents and Depends, dpkg -x into a scratch root and the
# installed programs run from there (tests/package/test_deb.sh). Off in the
# sanitizer build: a package of instrumented programs is not what users install.
option(SEAMLINE_PACKAGE_TEST "Build the .deb and run the unpacked programs (test package.deb)" ON)
if(SEAMLINE_PACKAGE_TEST)
  add_test(NAME package.deb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/test_deb.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   ${PROJECT_VERSION} ${CMAKE_CPACK_COMMAND})
  set_tests_properties(package.deb PROPERTIES TIMEOUT 600 LABELS package)
endif()

# The workbench's session reader alone, as its fuzz target builds it (Qt Core, no display).
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
seamline_add_test(test_session_file app/test_session_file.cpp ${PROJECT_SOURCE_DIR}/src/app/session_file.cpp
                  ${PROJECT_SOURCE_DIR}/src/app/weld_settings_json.cpp)
target_link_libraries(test_session_file PRIVATE seamline_edit seamline_poses Qt5::Core Qt5::Widgets nlohmann_json::nlohmann_json)
# What the workbench keeps for fast re-runs: its memory rule alone, no Qt.
seamline_add_test(test_rerun_memory app/test_rerun_memory.cpp ${PROJECT_SOURCE_DIR}/src/app/jobs/rerun_memory.cpp)

# Benchmarks are no tests: the sanitizer build leaves them out.
option(SEAMLINE_BUILD_BENCHMARKS "Build the benchmarks (tests/bench)" ON)
if(SEAMLINE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(EXISTS "${SEAMLINE_REAL_SCANS}/table_tee_45deg_long_clamps.pcd")
  message(STATUS "Real scans found in ${SEAMLINE_REAL_SCANS}: registering the evaluation test")
  add_subdirectory(eval)
else()
  message(STATUS "No real scans at ${SEAMLINE_REAL_SCANS}: the evaluation test is not registered")
endif()

add_subdirectory(gui)
add_subdirectory(fuzz)
