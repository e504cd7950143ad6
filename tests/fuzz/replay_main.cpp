// A main for the fuzz targets when they are built without libFuzzer (GCC, the
// default and sanitizer builds): runs the target once on every file given, or
// on every file in the folders given. So the committed corpus, with every
// input that once crashed a reader, is a regression test in every build.
//
// It fails (exit 1) when a path given does not exist, when there is no input,
// when an input makes the target throw anything but seamline::Error (which the
// targets catch: a reader's message) or return non-zero, and when the corpus
// never gets both a value and a refusal from the readers: a corpus holds valid
// seeds and inputs that once broke a reader, so a reader that refuses or accepts
// everything is broken too. A crash or an abort() in a target fails it anyway.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

// The files of the paths given; false (with a message) for a path that is not there.
bool collect(int argc, char** argv, std::vector<fs::path>& files) {
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      std::fprintf(stderr, "'%s' is no file or folder\n", argv[i]);
      return false;
    }
  }
  return true;
}

// Runs the target on one file; false (with a message) when it broke the contract.
bool replay(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    if (LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()) == 0) return true;
    std::fprintf(stderr, "%s: the target returned non-zero\n", f.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: an exception other than seamline::Error escaped the reader: %s\n", f.c_str(), e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: a non-standard exception escaped the reader\n", f.c_str());
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<fs::path> files;
  if (!collect(argc, argv, files)) return 1;
  if (files.empty()) {
    std::fprintf(stderr, "no input files\n");
    return 1;
  }
  std::size_t broken = 0;
  for (const auto& f : files) broken += !replay(f);
  const seamline::fuzz::Outcomes& o = seamline::fuzz::outcomes();
  std::printf("%zu inputs ran: %zu reads gave a value, %zu a message (seamline::Error), %zu broke the contract\n",
              files.size(), o.accepted, o.refused, broken);
  if (broken > 0) return 1;
  if (o.accepted == 0 || o.refused == 0) {
    std::fprintf(stderr,
                 "the corpus got %s from the readers: valid seeds must give a value and broken inputs a message\n",
                 o.accepted == 0 ? "no value" : "no message");
    return 1;
  }
  return 0;
}
