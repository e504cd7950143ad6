#pragma once
// A chessboard calibration target rendered into the simulated camera's colour
// image: a flat textured plane in the scene, anti-aliased by supersampling,
// with the image noise of a colour camera.
//
// The board's frame (as OpenCV's object points): inner corner (c, r) at
// (c * square, r * square, 0), c = 0..cols-1 along x, r = 0..rows-1 along y;
// z = x cross y points into the board from its printed face. The square
// diagonally outside corner (0, 0) is dark; a board whose cols + rows is odd
// (9 x 6 inner corners: 10 x 7 squares) then looks different turned by 180 deg,
// so its frame is unambiguous. A white margin of `margin` squares surrounds it.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "sim/scenes.h"
#include "sim/simulator.h"

namespace seamline::sim {

struct ChessboardTarget {
  int cols = 9, rows = 6;  // inner corners
  double square = 0.025;   // m
  double margin = 1.0;     // squares of white border
  Eigen::Isometry3d world_from_board = Eigen::Isometry3d::Identity();
};

// A board lying face up on the table, its first inner corner at `corner` (world).
ChessboardTarget boardOnTable(const Eigen::Vector3d& corner, int cols = 9, int rows = 6, double square = 0.025);

struct ColourImage {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row-major
};

struct ImageNoise {
  double sigma = 2.0;  // grey levels (0-255) of Gaussian noise per channel
  int samples = 3;     // rays per pixel along each axis (anti-aliasing)
  std::uint64_t seed = 1;
};

// The camera's colour image of the board and, when `scene` is not null, of the
// scene's solids around it (the board drawn where it is nearer than they are).
ColourImage renderChessboard(const Scene* scene, const ChessboardTarget& board, const Camera& camera,
                             const ImageNoise& noise);

}  // namespace seamline::sim
