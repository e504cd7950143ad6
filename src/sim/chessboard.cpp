#include "sim/chessboard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "sim/convex_solid.h"

namespace seamline::sim {

namespace {

constexpr double kDark = 25, kLight = 225;

// The board's reflectance at board coordinates (x, y) in metres; negative when
// outside the board (the ray goes on).
double boardShade(const ChessboardTarget& b, double x, double y) {
  const double cx = x / b.square, cy = y / b.square;
  const double lo = -1 - b.margin;
  if (cx < lo || cy < lo || cx > b.cols + b.margin || cy > b.rows + b.margin) return -1;
  // Squares span cells -1..cols-1 by -1..rows-1; the cell (-1, -1) is dark.
  if (cx < -1 || cy < -1 || cx >= b.cols || cy >= b.rows) return kLight;
  const long i = static_cast<long>(std::floor(cx)), j = static_cast<long>(std::floor(cy));
  return ((i + j) % 2 == 0) ? kDark : kLight;
}

struct BoardPlane {
  Eigen::Vector3d origin, normal;
  Eigen::Isometry3d board_from_world;
};

// The shade (0-255 grey) seen along world ray eye + t dir, or -1 for nothing.
Rgb shadeOfRay(const Scene* scene, const ChessboardTarget& board, const BoardPlane& plane, const Eigen::Vector3d& eye,
               const Eigen::Vector3d& dir, bool& hit_anything) {
  double tBoard = std::numeric_limits<double>::infinity();
  double boardValue = -1;
  const double denom = plane.normal.dot(dir);
  if (std::abs(denom) > 1e-12) {
    const double t = plane.normal.dot(plane.origin - eye) / denom;
    if (t > 0) {
      const Eigen::Vector3d q = plane.board_from_world * (eye + t * dir);
      boardValue = boardShade(board, q.x(), q.y());
      if (boardValue >= 0) tBoard = t;
    }
  }
  RayHit hit;
  const bool solid = scene && intersectAll(scene->solids, scene->cylinders, eye, dir, hit) && hit.t < tBoard;
  hit_anything = solid || boardValue >= 0;
  if (solid) {
    const std::size_t ns = scene->solids.size();
    const Rgb a = static_cast<std::size_t>(hit.solid) < ns ? scene->solids[hit.solid].albedo
                                                           : scene->cylinders[hit.solid - ns].albedo;
    const double shade = 0.3 + 0.7 * std::abs(hit.normal.dot(dir.normalized()));
    return Rgb{static_cast<std::uint8_t>(a.r * shade), static_cast<std::uint8_t>(a.g * shade),
               static_cast<std::uint8_t>(a.b * shade)};
  }
  const auto g = static_cast<std::uint8_t>(std::max(0.0, boardValue));
  return Rgb{g, g, g};
}

}  // namespace

ChessboardTarget boardOnTable(const Eigen::Vector3d& corner, int cols, int rows, double square) {
  ChessboardTarget b;
  b.cols = cols;
  b.rows = rows;
  b.square = square;
  // Face up: board x along world x, board y along world -y, so z points down into the table.
  b.world_from_board.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  b.world_from_board.translation() = corner;
  return b;
}

ColourImage renderChessboard(const Scene* scene, const ChessboardTarget& board, const Camera& cam,
                             const ImageNoise& noise) {
  ColourImage img;
  img.width = cam.width;
  img.height = cam.height;
  img.pixels.assign(static_cast<std::size_t>(cam.width) * cam.height, Rgb{90, 90, 90});
  BoardPlane plane;
  plane.origin = board.world_from_board.translation();
  plane.normal = board.world_from_board.linear().col(2);
  plane.board_from_world = board.world_from_board.inverse();
  const int S = std::max(1, noise.samples);
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      double r = 0, g = 0, b = 0;
      int n = 0;
      for (int sv = 0; sv < S; ++sv)
        for (int su = 0; su < S; ++su) {
          // Sub-pixel centres: pixel (u, v) covers u - 0.5 .. u + 0.5.
          const double pu = u - 0.5 + (su + 0.5) / S, pv = v - 0.5 + (sv + 0.5) / S;
          const Eigen::Vector3d dir =
              cam.world_from_camera * Eigen::Vector3d((pu - cam.cx) / cam.fx, (pv - cam.cy) / cam.fy, 1);
          bool any = false;
          const Rgb c = shadeOfRay(scene, board, plane, cam.eye, dir, any);
          if (!any) continue;
          r += c.r;
          g += c.g;
          b += c.b;
          ++n;
        }
      if (n == 0) continue;
      // Rays that hit nothing see the grey background.
      const double miss = S * S - n;
      auto mean = [&](double sum) { return static_cast<std::uint8_t>(std::lround((sum + 90 * miss) / (S * S))); };
      img.pixels[static_cast<std::size_t>(v) * cam.width + u] = Rgb{mean(r), mean(g), mean(b)};
    }
  }
  // Sensor noise in one seeded pass, so a seed repeats exactly.
  std::mt19937_64 rng(noise.seed);
  std::normal_distribution<double> gauss(0.0, noise.sigma);
  if (noise.sigma > 0)
    for (Rgb& p : img.pixels) {
      auto add = [&](std::uint8_t c) {
        return static_cast<std::uint8_t>(std::lround(std::clamp(c + gauss(rng), 0.0, 255.0)));
      };
      p = Rgb{add(p.r), add(p.g), add(p.b)};
    }
  return img;
}

}  // namespace seamline::sim
