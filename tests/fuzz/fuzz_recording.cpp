// Fuzz target: a recording's index (capture --backend playback): the input is
// intrinsics.yaml, a line "----", associations.txt; every frame is then grabbed
// (the images of the seed recording are in the folder).
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "capture/playback/recording.h"
#include "core/errors.h"
#include "fuzz/fuzz_support.h"

namespace {

// The frames the seed indexes name: 4x3 depth and colour, and a depth image of
// another size (a frame that does not match its intrinsics).
void writeFrames(const std::string& folder) {
  std::filesystem::create_directories(folder + "/rgb");
  std::filesystem::create_directories(folder + "/depth");
  cv::Mat depth(3, 4, CV_16UC1, cv::Scalar(1000));
  cv::imwrite(folder + "/depth/000000.png", depth);
  cv::imwrite(folder + "/rgb/000000.png", cv::Mat(3, 4, CV_8UC3, cv::Scalar(10, 20, 30)));
  cv::imwrite(folder + "/depth/000001.png", cv::Mat(5, 2, CV_16UC1, cv::Scalar(7)));
  cv::imwrite(folder + "/rgb/000001.png", cv::Mat(1, 1, CV_8UC3, cv::Scalar(0, 0, 0)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& s = seamline::fuzz::scratch();
  static const bool frames = (writeFrames(s.folder()), true);
  (void)frames;
  const std::string all = seamline::fuzz::text(data, size);
  s.file("intrinsics.yaml", seamline::fuzz::part(all, 0));
  s.file("associations.txt", seamline::fuzz::part(all, 1));
  try {
    seamline::capture::PlaybackSource source(s.folder());
    source.open("");
    source.start();
    seamline::capture::RgbdFrame frame;
    for (int i = 0; i < 64; ++i)
      if (!source.grab(frame).ok) break;
    seamline::fuzz::accepted();
  } catch (const seamline::Error&) {
    seamline::fuzz::refused();
  }
  return 0;
}
