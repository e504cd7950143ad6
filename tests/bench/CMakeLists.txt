# Benchmarks print ratios against a reference run in the same process; they are
# not tests (no timing is asserted). Run: build/bin/bench_edges
add_executable(bench_edges bench_edges.cpp reference_pipeline.cpp alloc_count.cpp)
target_include_directories(bench_edges PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_edges PRIVATE seamline_test_support seamline_edges seamline_sim seamline_core
                      seamline_warnings ${PCL_SEGMENTATION_LIBRARIES} ${PCL_FILTERS_LIBRARIES}
                      ${PCL_SAMPLE_CONSENSUS_LIBRARIES} seamline_pcl)

add_executable(accuracy_report accuracy_report.cpp)
target_include_directories(accuracy_report PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(accuracy_report PRIVATE seamline_test_support seamline_edges seamline_sim seamline_core
                      seamline_warnings)

add_executable(bench_seam bench_seam.cpp)
target_link_libraries(bench_seam PRIVATE seamline_test_support seamline_seam seamline_sim seamline_core seamline_warnings)

# Our pipeline against CGAL's Efficient RANSAC on the same clouds (libcgal-dev,
# header-only; the strongest plane detector Debian has: docs/benchmarks.md).
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(bench_cgal bench_cgal.cpp alloc_count.cpp)
  target_include_directories(bench_cgal PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_cgal PRIVATE CGAL::CGAL seamline_edges seamline_sim seamline_core seamline_warnings)
else()
  message(STATUS "CGAL not found: bench_cgal is not built (scripts/install-deps.sh installs libcgal-dev)")
endif()

# The workbench's rendering and responsiveness; needs a display: run under xvfb-run.
add_executable(bench_view bench_view.cpp)
target_link_libraries(bench_view PRIVATE seamline_app seamline_sim seamline_warnings)

# Our ICP (merge --refine) against PCL's on the same samples.
add_executable(bench_icp bench_icp.cpp alloc_count.cpp)
target_include_directories(bench_icp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_icp PRIVATE seamline_registration seamline_sim seamline_core seamline_warnings seamline_pcl
                      ${PCL_REGISTRATION_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES})
# GCC 12's -Warray-bounds on Eigen's SSE loads inlined from PCL's registration headers (third-party).
set_source_files_properties(bench_icp.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)

# Cancel latency per long stage on 4 M points; `bench_cancel build/bin/seamline-cli` adds Ctrl+C to the CLI.
add_executable(bench_cancel bench_cancel.cpp)
target_link_libraries(bench_cancel PRIVATE seamline_edges seamline_sim seamline_core seamline_warnings Threads::Threads)
