#pragma once
// The calibration target's pose from a colour image: a chessboard's inner
// corners (OpenCV's findChessboardCornersSB, sub-pixel), the board's pose by
// solvePnP with the colour camera's intrinsics. The board's frame is the one of
// src/sim/chessboard.h: inner corner (c, r) at (c, r, 0) squares, the square
// outside corner (0, 0) dark; a board seen turned by 180 deg is turned back by
// that square's shade, so every image gives the same frame.
#include <cstdint>
#include <string>
#include <vector>

#include "calib/hand_eye_io.h"
#include "core/progress.h"
#include "core/types.h"

namespace seamline::calib {

struct Board {
  int cols = 9, rows = 6;  // inner corners along x and y
  double square = 0.025;   // m
};
// "WxH:SQUARE_M", e.g. "9x6:0.025". Throws Error when malformed, when a side has
// fewer than 3 inner corners, or when cols + rows is even (a board that looks
// the same turned by 180 deg: its pose would be ambiguous).
Board parseBoard(const std::string& text);

// The colour camera: pinhole, with OpenCV's distortion coefficients (k1 k2 p1
// p2 [k3 ...]) when known.
struct CameraIntrinsics {
  int width = 0, height = 0;              // px
  double fx = 0, fy = 0, cx = 0, cy = 0;  // px
  std::vector<double> distortion;
};
// YAML: a recording's intrinsics.yaml (its `color:` entry) or a map with
// width, height, fx, fy, cx, cy and optional distortion [k1, k2, p1, p2, k3].
CameraIntrinsics parseIntrinsicsText(const std::string& text, const std::string& name);
CameraIntrinsics readIntrinsicsFile(const std::string& path);

// The images of a folder (png, jpg, jpeg: what core/image_file reads), in natural order of
// their names (2.png before 10.png). A recording folder (with rgb/) gives its
// rgb/ images. Throws Error when there are none.
std::vector<std::string> listImages(const std::string& folder);

// Finds the board in an 8-bit RGB image (row-major). Not found: found false and
// the reason. Throws Error when the image's size is not the intrinsics'.
BoardView detectBoard(const std::vector<Rgb>& pixels, int width, int height, const Board& board,
                      const CameraIntrinsics& intrinsics);
// The same for an image file; a file that cannot be read is an Error.
BoardView detectBoardInFile(const std::string& path, const Board& board, const CameraIntrinsics& intrinsics);

// Every image, with progress and cancel (each image is a step).
std::vector<BoardView> detectBoards(const std::vector<std::string>& images, const Board& board,
                                    const CameraIntrinsics& intrinsics, Progress* progress = nullptr);

// The pose pairs of the images whose board was found (flange poses in the
// images' order). Throws Error when the counts differ.
std::vector<PosePair> pairsFromViews(const std::vector<BoardView>& views, const std::vector<Eigen::Isometry3d>& flange);

}  // namespace seamline::calib
