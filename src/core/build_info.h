#pragma once
// What this build is: the version (from the top CMakeLists' project(VERSION), the
// one place it is set), the optional capture backends compiled in, and where the
// installed configuration and samples are. Both programs' --version print it.

#include <string>

namespace seamline {

struct BuildInfo {
  std::string version;     // "0.1.0"
  bool realsense = false;  // the RealSense backend (Intel's SDK was found)
  bool freenect = false;   // the Kinect v1 backend through libfreenect
};

BuildInfo buildInfo();

// <prefix>/share/seamline of the running executable (<prefix>/bin/PROGRAM), when it
// holds config/default.yaml: an installed program finds its files relative to where
// it was installed (a .deb, cmake --install --prefix, a folder unpacked anywhere),
// never in the source tree. Empty when run from a build folder.
std::string installedDataDir();

// "PROGRAM 0.1.0 (RealSense: no, Kinect via libfreenect: yes)" and a second line
// naming the installed data folder (or saying there is none).
std::string versionText(const std::string& program);

}  // namespace seamline
