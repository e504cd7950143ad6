#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "sim/sensor_model.h"

namespace seamline::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// Beyond this incidence angle a structured-light or stereo sensor returns nothing.
constexpr double kMinIncidenceCos = 0.15;

bool projects(const Camera& cam, const Eigen::Vector3d& pc) {
  if (pc.z() <= 0) return false;
  const double u = cam.fx * pc.x() / pc.z() + cam.cx;
  const double v = cam.fy * pc.y() / pc.z() + cam.cy;
  return u >= 0 && v >= 0 && u <= cam.width - 1 && v <= cam.height - 1;
}

// True when the camera sees point q of a face with outward normal n.
bool sees(const Scene& scene, const Camera& cam, const Eigen::Vector3d& q, const Eigen::Vector3d& n) {
  if (!projects(cam, cam.toCamera(q))) return false;
  const Eigen::Vector3d d = q - cam.eye;
  const double dist = d.norm();
  if (n.dot(-d) / dist < kMinIncidenceCos) return false;  // the renderer drops these too
  RayHit hit;
  if (!intersectAll(scene.solids, scene.cylinders, cam.eye, d / dist, hit)) return false;
  return hit.t >= dist - 0.001;
}

// Distance from q to the marker's centreline under half its width.
bool onMarker(const Marker& m, const Eigen::Vector3d& q) {
  const double r2 = 0.25 * m.width * m.width;
  for (std::size_t i = 1; i < m.centreline.size(); ++i) {
    const Eigen::Vector3d& a = m.centreline[i - 1];
    if ((q - a).squaredNorm() > (r2 + 1e-4)) continue;  // segments are 0.5 mm: a cheap reject
    const Eigen::Vector3d ab = m.centreline[i] - a;
    const double t = std::clamp((q - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    if ((a + t * ab - q).squaredNorm() <= r2) return true;
  }
  return false;
}

TruthEdge truthOf(const Scene& scene, const Camera& cam, const TrueEdge& e) {
  TruthEdge out;
  out.concave = e.concave;
  out.seam = e.seam;
  out.full_p0 = cam.toCamera(e.p0);
  out.full_p1 = cam.toCamera(e.p1);
  const double len = (e.p1 - e.p0).norm();
  const int n = std::max(2, static_cast<int>(std::ceil(len / 0.001)) + 1);
  int bestStart = -1, bestLen = 0, runStart = -1, visible = 0;
  for (int i = 0; i <= n; ++i) {
    bool ok = false;
    if (i < n) {
      const Eigen::Vector3d p = e.p0 + (e.p1 - e.p0) * (double(i) / (n - 1));
      ok = sees(scene, cam, p + 0.004 * e.u0 + 0.0005 * e.n0, e.n0) &&
           sees(scene, cam, p + 0.004 * e.u1 + 0.0005 * e.n1, e.n1);
    }
    if (ok) {
      ++visible;
      if (runStart < 0) runStart = i;
    } else if (runStart >= 0) {
      if (i - runStart > bestLen) {
        bestLen = i - runStart;
        bestStart = runStart;
      }
      runStart = -1;
    }
  }
  out.visible_fraction = double(visible) / n;
  if (bestLen >= 2) {
    const Eigen::Vector3d a = e.p0 + (e.p1 - e.p0) * (double(bestStart) / (n - 1));
    const Eigen::Vector3d b = e.p0 + (e.p1 - e.p0) * (double(bestStart + bestLen - 1) / (n - 1));
    out.p0 = cam.toCamera(a);
    out.p1 = cam.toCamera(b);
  } else {
    out.p0 = out.full_p0;
    out.p1 = out.full_p1;
  }
  return out;
}

}  // namespace

Camera makeCamera(const SimParams& p, const Scene& scene) {
  const SensorModel model = makeSensorModel(p.sensor);
  Camera cam;
  cam.width = p.width;
  cam.height = p.height;
  cam.fx = cam.fy = p.focal_px > 0 ? p.focal_px : model.nominal_focal_px * p.width / 640.0;
  // A line scanner covers the same field of view with fewer, farther rows.
  cam.height = std::max(2, p.height / model.row_stride);
  cam.fy = cam.fx / model.row_stride;
  cam.cx = (p.width - 1) / 2.0;
  cam.cy = (cam.height - 1) / 2.0;
  const double az = (scene.base_azimuth_deg + p.azimuth_deg) * kDeg;
  const double el = p.elevation_deg * kDeg;
  const Eigen::Vector3d dir(std::cos(az) * std::cos(el), std::sin(az) * std::cos(el), std::sin(el));
  cam.eye = scene.target + p.distance * dir;
  const Eigen::Vector3d forward = (scene.target - cam.eye).normalized();
  Eigen::Vector3d up(0, 0, 1);
  if (std::abs(forward.dot(up)) > 0.999) up = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d x = forward.cross(up).normalized();
  const Eigen::Vector3d y = forward.cross(x);
  cam.world_from_camera.col(0) = x;
  cam.world_from_camera.col(1) = y;
  cam.world_from_camera.col(2) = forward;
  return cam;
}

SimOutput simulate(const std::string& scene_name, const SimParams& params) {
  const Scene scene = makeScene(scene_name, params.table, params.marker, params.tilt_deg);
  return simulate(scene, params, makeCamera(params, scene));
}

SimOutput simulate(const Scene& scene, const SimParams& params, const Camera& camera) {
  const SensorModel model = makeSensorModel(params.sensor);
  SimOutput out;
  out.camera = camera;
  const Camera& cam = out.camera;
  const int W = cam.width, H = cam.height;
  const std::size_t N = static_cast<std::size_t>(W) * H;

  // Clean depth (z in the camera frame), incidence cosine and shade per pixel.
  std::vector<double> depth(N, std::numeric_limits<double>::quiet_NaN());
  std::vector<Rgb> colour(N);
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector3d rc((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const Eigen::Vector3d rw = cam.world_from_camera * rc;
      RayHit hit;
      if (!intersectAll(scene.solids, scene.cylinders, cam.eye, rw, hit)) continue;
      const double cosi = std::abs(hit.normal.dot(rw.normalized()));
      if (cosi < kMinIncidenceCos) continue;
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      depth[i] = hit.t;  // rc.z == 1, so t is the depth
      const std::size_t ns = scene.solids.size();
      Rgb a = static_cast<std::size_t>(hit.solid) < ns ? scene.solids[hit.solid].albedo
                                                        : scene.cylinders[hit.solid - ns].albedo;
      if (!scene.markers.empty()) {
        const Eigen::Vector3d q = cam.eye + hit.t * rw;
        for (const Marker& m : scene.markers)
          if (hit.normal.dot(m.up) > m.min_facing && onMarker(m, q)) a = m.albedo;
      }
      const double shade = 0.3 + 0.7 * cosi;
      colour[i] = Rgb{static_cast<std::uint8_t>(a.r * shade), static_cast<std::uint8_t>(a.g * shade),
                      static_cast<std::uint8_t>(a.b * shade)};
    }
  }

  // Noise, flying pixels and outliers in one seeded pass, so a seed repeats exactly.
  std::mt19937_64 rng(params.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::vector<double> noisy = depth;
  const bool effects = model.noisy;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double z = depth[i];
      if (!std::isfinite(z)) continue;
      double zn = z;
      if (effects) {
        // A depth edge mixes foreground and background in the sensor's window.
        double farther = z;
        const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int uu = u + du[k], vv = v + dv[k];
          if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
          const double zz = depth[static_cast<std::size_t>(vv) * W + uu];
          if (std::isfinite(zz) && zz - z > 0.02 && zz > farther) farther = zz;
        }
        if (farther > z && uni(rng) < params.flying_pixel_rate) zn = z + uni(rng) * (farther - z);
        if (uni(rng) < params.outlier_rate) zn = z * (0.8 + 0.4 * uni(rng));
        zn += model.depthSigma(z) * gauss(rng);
        if (model.depth_unit > 0) zn = std::round(zn / model.depth_unit) * model.depth_unit;
      }
      noisy[i] = zn;
    }
  }

  PointCloud& cloud = out.cloud;
  cloud.width = static_cast<std::uint32_t>(W);
  cloud.height = static_cast<std::uint32_t>(H);
  cloud.points.assign(N, Eigen::Vector3f(kNaN, kNaN, kNaN));
  cloud.colors.assign(N, Rgb{});
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double z = noisy[i];
      if (!std::isfinite(z) || z <= 0) continue;
      cloud.points[i] = Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx * z),
                                        static_cast<float>((v - cam.cy) / cam.fy * z), static_cast<float>(z));
      cloud.colors[i] = colour[i];
    }
  }

  out.truth.scene = scene.name;
  for (const auto& e : scene.edges) out.truth.edges.push_back(truthOf(scene, cam, e));
  for (const auto& c : scene.curves) {
    TruthCurve tc;
    tc.center = cam.toCamera(c.center);
    tc.axis = cam.world_from_camera.transpose() * c.axis;
    tc.radius = c.radius;
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      tc.points.push_back(cam.toCamera(c.points[k]));
      tc.visible.push_back(sees(scene, cam, c.points[k] + 0.004 * c.u0[k] + 0.0005 * c.n0[k], c.n0[k]) &&
                           sees(scene, cam, c.points[k] + 0.004 * c.u1[k] + 0.0005 * c.n1[k], c.n1[k]));
    }
    out.truth.curves.push_back(tc);
  }
  for (const auto& c : scene.corners) {
    TruthCorner tc;
    tc.point = cam.toCamera(c);
    tc.visible = projects(cam, tc.point);
    out.truth.corners.push_back(tc);
  }
  for (const Marker& m : scene.markers) {
    std::vector<Eigen::Vector3d> path;
    for (const auto& p : m.centreline) path.push_back(cam.toCamera(p));
    out.truth.paths.push_back(path);
  }
  return out;
}

std::string formatTruthFile(const Truth& truth) {
  std::ostringstream s;
  s << "# seamline truth v1\n# scene: " << truth.scene << "\n# frame: sensor\n"
    << "# edge x0 y0 z0 x1 y1 z1 concave seam visible_fraction   (the visible part)\n"
    << "# corner x y z visible\n";
  char buf[256];
  for (const auto& e : truth.edges) {
    std::snprintf(buf, sizeof buf, "edge %.6f %.6f %.6f %.6f %.6f %.6f %d %d %.3f\n", e.p0.x(), e.p0.y(),
                  e.p0.z(), e.p1.x(), e.p1.y(), e.p1.z(), e.concave ? 1 : 0, e.seam ? 1 : 0,
                  e.visible_fraction);
    s << buf;
  }
  for (const auto& c : truth.corners) {
    std::snprintf(buf, sizeof buf, "corner %.6f %.6f %.6f %d\n", c.point.x(), c.point.y(), c.point.z(),
                  c.visible ? 1 : 0);
    s << buf;
  }
  for (std::size_t k = 0; k < truth.paths.size(); ++k)
    for (const auto& p : truth.paths[k]) {
      std::snprintf(buf, sizeof buf, "path %zu %.6f %.6f %.6f\n", k, p.x(), p.y(), p.z());
      s << buf;
    }
  for (std::size_t k = 0; k < truth.curves.size(); ++k) {
    const TruthCurve& c = truth.curves[k];
    std::snprintf(buf, sizeof buf, "cylinder %zu %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", k, c.center.x(), c.center.y(),
                  c.center.z(), c.axis.x(), c.axis.y(), c.axis.z(), c.radius);
    s << buf;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      std::snprintf(buf, sizeof buf, "curve %zu %.6f %.6f %.6f %d\n", k, c.points[i].x(), c.points[i].y(),
                    c.points[i].z(), c.visible[i] ? 1 : 0);
      s << buf;
    }
  }
  return s.str();
}

void writeTruthFile(const Truth& truth, const std::string& path) {
  const std::string text = formatTruthFile(truth);
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

Truth readTruthFile(const std::string& path) {
  std::istringstream in(readTextFile(path));
  std::string line;
  Truth t;
  bool version = false;
  while (std::getline(in, line)) {
    if (!version) {
      if (line.rfind("# seamline truth v1", 0) != 0) throw Error("'" + path + "' is not a seamline truth v1 file");
      version = true;
      continue;
    }
    if (line.rfind("# scene:", 0) == 0) {
      std::istringstream(line.substr(8)) >> t.scene;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string kind;
    ls >> kind;
    if (kind == "edge") {
      TruthEdge e;
      int concave = 0, seam = 0;
      ls >> e.p0.x() >> e.p0.y() >> e.p0.z() >> e.p1.x() >> e.p1.y() >> e.p1.z() >> concave >> seam >>
          e.visible_fraction;
      if (!ls) throw Error("'" + path + "': bad edge row: " + line);
      e.concave = concave != 0;
      e.seam = seam != 0;
      e.full_p0 = e.p0;
      e.full_p1 = e.p1;
      t.edges.push_back(e);
    } else if (kind == "path") {
      std::size_t k = 0;
      Eigen::Vector3d p;
      ls >> k >> p.x() >> p.y() >> p.z();
      if (!ls || k > 1000) throw Error("'" + path + "': bad path row: " + line);
      if (t.paths.size() <= k) t.paths.resize(k + 1);
      t.paths[k].push_back(p);
    } else if (kind == "cylinder" || kind == "curve") {
      std::size_t k = 0;
      ls >> k;
      if (!ls || k > 1000) throw Error("'" + path + "': bad " + kind + " row: " + line);
      if (t.curves.size() <= k) t.curves.resize(k + 1);
      TruthCurve& c = t.curves[k];
      if (kind == "cylinder") {
        ls >> c.center.x() >> c.center.y() >> c.center.z() >> c.axis.x() >> c.axis.y() >> c.axis.z() >> c.radius;
      } else {
        Eigen::Vector3d p;
        int vis = 0;
        ls >> p.x() >> p.y() >> p.z() >> vis;
        c.points.push_back(p);
        c.visible.push_back(vis != 0);
      }
      if (!ls) throw Error("'" + path + "': bad " + kind + " row: " + line);
    } else if (kind == "corner") {
      TruthCorner c;
      int vis = 0;
      ls >> c.point.x() >> c.point.y() >> c.point.z() >> vis;
      if (!ls) throw Error("'" + path + "': bad corner row: " + line);
      c.visible = vis != 0;
      t.corners.push_back(c);
    }
  }
  if (!version) throw Error("'" + path + "' is empty");
  return t;
}

}  // namespace seamline::sim
