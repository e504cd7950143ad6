#pragma once
// What the fuzz targets share. A reader's contract: whatever the bytes, it
// returns a value or throws seamline::Error with a message; anything else (a
// signal, a sanitizer report, another exception type, an allocation beyond
// libFuzzer's limit) is a finding. So each target catches Error only (counted as
// refused; a value as accepted) and lets every other exception escape, which
// libFuzzer reports as a crash and the replay (replay_main.cpp) as a failure.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace seamline::fuzz {

// What the readers did with the inputs so far: each read of a target ends in one
// of the two (the replay checks that a corpus has both and nothing else).
struct Outcomes {
  std::size_t accepted = 0;  // a value
  std::size_t refused = 0;   // seamline::Error, with a message
};
inline Outcomes& outcomes() {
  static Outcomes o;
  return o;
}
inline void accepted() { ++outcomes().accepted; }
inline void refused() { ++outcomes().refused; }

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// A folder of this process, removed when it exits normally. In /dev/shm when
// there is one: a fuzzer writes its files thousands of times a second.
class Scratch {
 public:
  Scratch() {
    namespace fs = std::filesystem;
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = access("/dev/shm", W_OK) == 0 ? fs::path("/dev/shm") : fs::path(tmp ? tmp : "/tmp");
    folder_ = (base / ("seamline-fuzz-" + std::to_string(getpid()))).string();
    fs::create_directories(folder_);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }
  const std::string& folder() const { return folder_; }

  // `name` in the folder, holding `bytes`.
  std::string file(const std::string& name, const std::string& bytes) const {
    const std::string path = folder_ + "/" + name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
  }

 private:
  std::string folder_;
};

inline const Scratch& scratch() {
  static const Scratch s;
  return s;
}

// Splits an input into parts at a line "----" (for targets that read several
// files, e.g. a recording's intrinsics.yaml and associations.txt).
inline std::string part(const std::string& all, int index) {
  std::size_t begin = 0;
  for (int i = 0; i < index; ++i) {
    const std::size_t sep = all.find("\n----\n", begin);
    if (sep == std::string::npos) return std::string();
    begin = sep + 6;
  }
  const std::size_t end = all.find("\n----\n", begin);
  return all.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

}  // namespace seamline::fuzz
