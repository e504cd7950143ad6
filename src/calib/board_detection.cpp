#include "calib/board_detection.h"

#include <yaml-cpp/yaml.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "calib/pose_math.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_file.h"

namespace seamline::calib {

namespace {

// Above this the corners do not fit a flat board seen by this camera.
constexpr double kMaxReprojectionPx = 1.5;

bool isDir(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Names compared with their digit runs as numbers: pose2.png before pose10.png.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
      while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
      std::string da = a.substr(i, ie - i), db = b.substr(j, je - j);
      da.erase(0, std::min(da.find_first_not_of('0'), da.size()));
      db.erase(0, std::min(db.find_first_not_of('0'), db.size()));
      if (da.size() != db.size()) return da.size() < db.size();
      if (da != db) return da < db;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j || (a.size() - i == b.size() - j && a < b);
}

bool isImageName(const std::string& name) {
  const auto dot = name.find_last_of('.');
  if (dot == std::string::npos) return false;
  std::string ext = name.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == "png" || ext == "jpg" || ext == "jpeg";
}

// The mean grey level in a 3x3 window around image point p (clamped to the image).
double greyAt(const cv::Mat& grey, const cv::Point2d& p) {
  double sum = 0;
  int n = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = std::clamp(static_cast<int>(std::lround(p.x)) + dx, 0, grey.cols - 1);
      const int y = std::clamp(static_cast<int>(std::lround(p.y)) + dy, 0, grey.rows - 1);
      sum += grey.at<unsigned char>(y, x);
      ++n;
    }
  return sum / n;
}

// Puts the corners into the board's frame: x from corner 0 along a row, y
// along the columns, z into the board (so the image shows x cross y away from
// the camera), and the dark square at (0, 0).
void canonicalOrder(std::vector<cv::Point2f>& corners, const Board& b, const cv::Mat& grey) {
  const cv::Point2f dx = corners[1] - corners[0], dy = corners[b.cols] - corners[0];
  if (dx.x * dy.y - dx.y * dy.x < 0)  // a mirrored order: each row reversed
    for (int r = 0; r < b.rows; ++r) std::reverse(corners.begin() + r * b.cols, corners.begin() + (r + 1) * b.cols);
  std::vector<cv::Point2f> grid;
  for (int r = 0; r < b.rows; ++r)
    for (int c = 0; c < b.cols; ++c) grid.emplace_back(static_cast<float>(c), static_cast<float>(r));
  const cv::Mat H = cv::findHomography(grid, corners);
  if (H.empty()) return;
  auto imageOf = [&](double c, double r) {
    const cv::Mat q = H * (cv::Mat_<double>(3, 1) << c, r, 1.0);
    return cv::Point2d(q.at<double>(0) / q.at<double>(2), q.at<double>(1) / q.at<double>(2));
  };
  // The first inner square is dark; the last one light when cols + rows is odd.
  const double first = greyAt(grey, imageOf(0.5, 0.5)), last = greyAt(grey, imageOf(b.cols - 1.5, b.rows - 1.5));
  if (first > last) std::reverse(corners.begin(), corners.end());
}

std::string fmt(const char* f, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

Board parseBoard(const std::string& text) {
  Board b;
  int cols = 0, rows = 0, used = 0;
  double square = 0;
  if (std::sscanf(text.c_str(), "%dx%d:%lf%n", &cols, &rows, &square, &used) != 3 || used != int(text.size()))
    throw Error("'" + text + "' is not WxH:SQUARE_M (inner corners and the square's side in metres, e.g. 9x6:0.025)");
  if (cols < 3 || rows < 3 || cols > 100 || rows > 100)
    throw Error("'" + text + "': a board needs 3 to 100 inner corners per side");
  if (!(square > 0.001 && square < 1)) throw Error("'" + text + "': the square's side must be 0.001 to 1 m");
  if ((cols + rows) % 2 == 0)
    throw Error("'" + text + "': a board of " + std::to_string(cols) + "x" + std::to_string(rows) +
                " inner corners looks the same turned by 180 deg, so its pose is ambiguous; use one with an odd and an "
                "even count (e.g. 9x6)");
  b.cols = cols;
  b.rows = rows;
  b.square = square;
  return b;
}

CameraIntrinsics parseIntrinsicsText(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error("intrinsics '" + name + "' is not valid YAML: " + e.msg);
  }
  YAML::Node n = root.IsMap() && root["color"] ? root["color"] : root;
  CameraIntrinsics k;
  try {
    if (!n.IsMap()) throw YAML::Exception(YAML::Mark::null_mark(), "not a map");
    k.width = n["width"].as<int>();
    k.height = n["height"].as<int>();
    k.fx = n["fx"].as<double>();
    k.fy = n["fy"].as<double>();
    k.cx = n["cx"].as<double>();
    k.cy = n["cy"].as<double>();
    if (n["distortion"]) k.distortion = n["distortion"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw Error("intrinsics '" + name +
                "' need width, height, fx, fy, cx, cy (px) and optionally distortion "
                "[k1, k2, p1, p2, k3], or a recording's color: entry");
  }
  const bool finite = std::isfinite(k.fx) && std::isfinite(k.fy) && std::isfinite(k.cx) && std::isfinite(k.cy) &&
                      std::all_of(k.distortion.begin(), k.distortion.end(), [](double d) { return std::isfinite(d); });
  if (k.width <= 0 || k.height <= 0 || k.width > 20000 || k.height > 20000 || !(k.fx > 0) || !(k.fy > 0) || !finite)
    throw Error("intrinsics '" + name + "': impossible values (sizes 1-20000 px, focal lengths above 0, finite)");
  const std::size_t nd = k.distortion.size();
  if (nd != 0 && nd != 4 && nd != 5 && nd != 8 && nd != 12 && nd != 14)
    throw Error("intrinsics '" + name + "': distortion needs 4, 5, 8, 12 or 14 coefficients (OpenCV's order)");
  return k;
}

CameraIntrinsics readIntrinsicsFile(const std::string& path) { return parseIntrinsicsText(readTextFile(path), path); }

std::vector<std::string> listImages(const std::string& folder) {
  if (!isDir(folder)) throw Error("--images '" + folder + "' is not a folder");
  const std::string dir = isDir(folder + "/rgb") ? folder + "/rgb" : folder;
  DIR* d = opendir(dir.c_str());
  if (!d) throw Error("cannot open the folder '" + dir + "': " + std::strerror(errno));
  std::vector<std::string> names;
  while (const dirent* e = readdir(d))
    if (isImageName(e->d_name)) names.push_back(e->d_name);
  closedir(d);
  std::sort(names.begin(), names.end(), naturalLess);
  if (names.empty()) throw Error("the folder '" + dir + "' has no images (png, jpg, jpeg)");
  for (auto& n : names) n = dir + "/" + n;
  return names;
}

BoardView detectBoard(const std::vector<Rgb>& pixels, int width, int height, const Board& board,
                      const CameraIntrinsics& k) {
  if (width != k.width || height != k.height)
    throw Error("the image is " + std::to_string(width) + "x" + std::to_string(height) +
                " px but the intrinsics are for " + std::to_string(k.width) + "x" + std::to_string(k.height) + " px");
  BoardView view;
  cv::Mat rgb(height, width, CV_8UC3, const_cast<Rgb*>(pixels.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  std::vector<cv::Point2f> corners;
  const bool found =
      cv::findChessboardCornersSB(grey, cv::Size(board.cols, board.rows), corners, cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!found || corners.size() != static_cast<std::size_t>(board.cols * board.rows)) {
    view.reason = "no " + std::to_string(board.cols) + "x" + std::to_string(board.rows) + " chessboard found";
    return view;
  }
  canonicalOrder(corners, board, grey);
  std::vector<cv::Point3f> object;
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      object.emplace_back(static_cast<float>(c * board.square), static_cast<float>(r * board.square), 0.f);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat dist = k.distortion.empty() ? cv::Mat() : cv::Mat(k.distortion, true);
  cv::Mat rvec, tvec;
  if (!cv::solvePnP(object, corners, K, dist, rvec, tvec, false, cv::SOLVEPNP_IPPE)) {
    view.reason = "the board's pose could not be solved";
    return view;
  }
  cv::solvePnPRefineLM(object, corners, K, dist, rvec, tvec);
  std::vector<cv::Point2f> projected;
  cv::projectPoints(object, rvec, tvec, K, dist, projected);
  double sum = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2f d = projected[i] - corners[i];
    sum += d.x * d.x + d.y * d.y;
  }
  view.reprojection_px = std::sqrt(sum / double(corners.size()));
  if (!(view.reprojection_px <= kMaxReprojectionPx) || tvec.at<double>(2) <= 0) {
    view.reason = "the corners do not fit a flat board (reprojection " + fmt("%.2f px", view.reprojection_px) +
                  "): a blurred image, or wrong intrinsics or board size";
    return view;
  }
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) view.target.linear()(r, c) = R.at<double>(r, c);
    view.target.translation()(r) = tvec.at<double>(r);
  }
  view.target = orthonormalised(view.target);
  view.found = true;
  return view;
}

BoardView detectBoardInFile(const std::string& path, const Board& board, const CameraIntrinsics& k) {
  const RgbImage rgb = readRgbImage(path);  // its Error names the file and what is wrong
  try {
    BoardView v = detectBoard(rgb.pixels, rgb.width, rgb.height, board, k);
    v.image = path;
    return v;
  } catch (const Error& e) {
    throw Error("'" + path + "': " + e.what());
  }
}

std::vector<BoardView> detectBoards(const std::vector<std::string>& images, const Board& board,
                                    const CameraIntrinsics& k, Progress* progress) {
  std::vector<BoardView> views;
  for (std::size_t i = 0; i < images.size(); ++i) {
    reportProgress(progress, double(i) / double(images.size()), "chessboards");
    views.push_back(detectBoardInFile(images[i], board, k));
  }
  reportProgress(progress, 1.0, "chessboards");
  return views;
}

std::vector<PosePair> pairsFromViews(const std::vector<BoardView>& views,
                                     const std::vector<Eigen::Isometry3d>& flange) {
  if (views.size() != flange.size())
    throw Error("there are " + std::to_string(views.size()) + " images but " + std::to_string(flange.size()) +
                " flange poses; give one flange pose per image, in the images' order");
  std::vector<PosePair> pairs;
  for (std::size_t i = 0; i < views.size(); ++i)
    if (views[i].found) pairs.push_back({flange[i], views[i].target});
  return pairs;
}

}  // namespace seamline::calib
