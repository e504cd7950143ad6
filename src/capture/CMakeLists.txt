find_path(OPENNI2_INCLUDE_DIR OpenNI.h PATH_SUFFIXES openni2 REQUIRED)
find_library(OPENNI2_LIBRARY OpenNI2 REQUIRED)
find_package(realsense2 QUIET)

add_library(seamline_capture
  capture_source.cpp
  capture_worker.cpp
  frame_pacer.cpp
  frame_processing.cpp
  openni2/openni2_source.cpp
  playback/recording.cpp
  sim/sim_source.cpp
  source_factory.cpp
)
target_include_directories(seamline_capture SYSTEM PRIVATE ${OPENNI2_INCLUDE_DIR})
target_link_libraries(seamline_capture
  PUBLIC seamline_sim seamline_core
  PRIVATE seamline_warnings ${OPENNI2_LIBRARY} yaml-cpp Threads::Threads)
if(realsense2_FOUND)
  message(STATUS "librealsense2 found: building the RealSense backend")
  target_sources(seamline_capture PRIVATE realsense/realsense_source.cpp)
  target_compile_definitions(seamline_capture PRIVATE SEAMLINE_HAVE_REALSENSE)
  target_link_libraries(seamline_capture PRIVATE realsense2::realsense2)
  set(SEAMLINE_FEATURE_REALSENSE 1 PARENT_SCOPE)
else()
  message(STATUS "librealsense2 not found: the RealSense backend is not built (see docs/capture.md)")
  set(SEAMLINE_FEATURE_REALSENSE 0 PARENT_SCOPE)
endif()

# Kinect v1 through libfreenect (Debian: libfreenect-dev); fakenect replays dumps.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FREENECT QUIET IMPORTED_TARGET GLOBAL libfreenect)
endif()
if(FREENECT_FOUND)
  message(STATUS "libfreenect found: building the Kinect v1 (freenect) backend")
  target_sources(seamline_capture PRIVATE freenect/freenect_source.cpp)
  target_compile_definitions(seamline_capture PRIVATE SEAMLINE_HAVE_FREENECT)
  target_link_libraries(seamline_capture PRIVATE PkgConfig::FREENECT ${CMAKE_DL_LIBS})
  set(SEAMLINE_FEATURE_FREENECT 1 PARENT_SCOPE)
else()
  message(STATUS "libfreenect not found: the Kinect v1 (freenect) backend is not built (install libfreenect-dev)")
  set(SEAMLINE_FEATURE_FREENECT 0 PARENT_SCOPE)
endif()
