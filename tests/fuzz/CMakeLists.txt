# Fuzz targets, one per reader (docs/testing.md). Two builds use them:
# - SEAMLINE_FUZZ (the `fuzz` preset, clang): libFuzzer with ASan and UBSan; the
#   ctest label `fuzz` runs each target for SEAMLINE_FUZZ_SECONDS (30 unless set
#   in the environment) from its committed seed corpus.
# - every other build: the same targets with a plain main that runs each input of
#   the corpus once (`fuzz.corpus.*`, part of the default suite), so an input that
#   once crashed a reader stays a regression test.
find_package(Qt5 REQUIRED COMPONENTS Core Widgets)

set(corpus_root ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(fuzz_targets)

function(seamline_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  if(SEAMLINE_FUZZ)
    add_executable(${target} fuzz_${name}.cpp ${ARG_SOURCES})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} fuzz_${name}.cpp replay_main.cpp ${ARG_SOURCES})
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} seamline_warnings)
  set(corpus ${corpus_root}/${name})
  if(SEAMLINE_FUZZ)
    add_test(NAME fuzz.${name}
      COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}> -DSEED=${corpus}
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -DARTIFACTS=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  else()
    add_test(NAME fuzz.corpus.${name} COMMAND ${target} ${corpus})
    set_tests_properties(fuzz.corpus.${name} PROPERTIES LABELS fuzz-corpus TIMEOUT 300)
  endif()
  set(fuzz_targets ${fuzz_targets} ${target} PARENT_SCOPE)
endfunction()

seamline_fuzz_target(pcd LIBS seamline_core)
seamline_fuzz_target(ply LIBS seamline_core)
seamline_fuzz_target(xyz LIBS seamline_core)
seamline_fuzz_target(lines LIBS seamline_poses seamline_core)
seamline_fuzz_target(path LIBS seamline_seam)
seamline_fuzz_target(paths LIBS seamline_seam)
seamline_fuzz_target(poses LIBS seamline_poses)
seamline_fuzz_target(pairs LIBS seamline_calib)
seamline_fuzz_target(calibration LIBS seamline_calib)
seamline_fuzz_target(handeye LIBS seamline_calib)
seamline_fuzz_target(config LIBS seamline_core)
# The session reader and the recording player: in the fuzz build only the sources
# they use, not the edge, simulator and capture libraries behind seamline_edit and
# seamline_capture (PCL, VTK, OpenNI2: most of a cold clang build's hour), so CI
# can build and run every target in minutes.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
set(src ${PROJECT_SOURCE_DIR}/src)
if(SEAMLINE_FUZZ)
  seamline_fuzz_target(session
    SOURCES ${src}/app/session_file.cpp ${src}/app/weld_settings_json.cpp ${src}/edit/line_set.cpp
            ${src}/edit/line_edit.cpp ${src}/edit/path_ops.cpp
    LIBS seamline_seam seamline_calib seamline_poses Qt5::Core Qt5::Widgets nlohmann_json::nlohmann_json)
  seamline_fuzz_target(recording
    SOURCES ${src}/capture/playback/recording.cpp ${src}/capture/frame_processing.cpp ${src}/capture/capture_source.cpp
    LIBS seamline_core ${OpenCV_LIBS} yaml-cpp)
else()
  # The session reader alone (not the workbench library): Qt Core, no display.
  seamline_fuzz_target(session SOURCES ${src}/app/session_file.cpp ${src}/app/weld_settings_json.cpp
                       LIBS seamline_edit seamline_calib seamline_poses Qt5::Core Qt5::Widgets nlohmann_json::nlohmann_json)
  seamline_fuzz_target(recording LIBS seamline_capture ${OpenCV_LIBS})
endif()
target_include_directories(fuzz_recording SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

add_custom_target(seamline_fuzzers DEPENDS ${fuzz_targets})
