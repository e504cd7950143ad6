# Registered only when the real scans exist (they are not part of the repository).
add_executable(eval_real_scans eval_real_scans.cpp)
target_link_libraries(eval_real_scans PRIVATE seamline_edges seamline_core seamline_warnings GTest::gtest_main)
target_compile_definitions(eval_real_scans PRIVATE SEAMLINE_REAL_SCANS="${SEAMLINE_REAL_SCANS}")
gtest_discover_tests(eval_real_scans DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS real-scans)
add_custom_target(eval-real-scans COMMAND eval_real_scans --gtest_filter=RealScans.Report DEPENDS eval_real_scans
                  COMMENT "Planes and lines per real scan")
