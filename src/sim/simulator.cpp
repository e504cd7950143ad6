#include "sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

#include "core/angles.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "sim/scene_cast.h"
#include "sim/sensor_artefacts.h"
#include "sim/sensor_model.h"

namespace seamline::sim {

namespace {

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
  SceneHit hit;
  if (!castRay(scene, cam.eye, d / dist, hit)) return false;
  return hit.hit.t >= dist - 0.001;
}

// Both faces of a seam seen at one point, by one of the cameras.
bool seesBoth(const Scene& scene, const std::vector<Camera>& cams, const Eigen::Vector3d& q0, const Eigen::Vector3d& n0,
              const Eigen::Vector3d& q1, const Eigen::Vector3d& n1) {
  for (const Camera& cam : cams)
    if (sees(scene, cam, q0, n0) && sees(scene, cam, q1, n1)) return true;
  return false;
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

// In the world frame; the caller maps it to the output frame.
TruthEdge truthOf(const Scene& scene, const std::vector<Camera>& cams, const TrueEdge& e) {
  TruthEdge out;
  out.concave = e.concave;
  out.seam = e.seam;
  out.joint = e.joint;
  out.gap = e.gap;
  out.high_low = e.high_low;
  out.weld_metal = e.weld_metal;
  out.tacks = e.tacks;
  out.full_p0 = e.p0;
  out.full_p1 = e.p1;
  const double len = (e.p1 - e.p0).norm();
  const int n = std::max(2, static_cast<int>(std::ceil(len / 0.001)) + 1);
  int bestStart = -1, bestLen = 0, runStart = -1, visible = 0;
  const double s = e.sample_distance;
  for (int i = 0; i <= n; ++i) {
    bool ok = false;
    if (i < n) {
      const Eigen::Vector3d p = e.p0 + (e.p1 - e.p0) * (double(i) / (n - 1));
      ok = seesBoth(scene, cams, p + s * e.u0 + e.o0 + 0.0005 * e.n0, e.n0, p + s * e.u1 + e.o1 + 0.0005 * e.n1, e.n1);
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
  out.p0 = out.full_p0;
  out.p1 = out.full_p1;
  if (bestLen >= 2) {
    out.p0 = e.p0 + (e.p1 - e.p0) * (double(bestStart) / (n - 1));
    out.p1 = e.p0 + (e.p1 - e.p0) * (double(bestStart + bestLen - 1) / (n - 1));
  }
  return out;
}

// Clean depth (z in the camera frame), incidence cosine, colour and metal per pixel.
struct CleanImage {
  std::vector<double> depth, cosi;
  std::vector<Rgb> colour;
  std::vector<std::uint8_t> metal;
};

CleanImage renderClean(const Scene& scene, const Camera& cam) {
  const int W = cam.width, H = cam.height;
  const std::size_t N = static_cast<std::size_t>(W) * H;
  CleanImage img;
  img.depth.assign(N, std::numeric_limits<double>::quiet_NaN());
  img.cosi.assign(N, 0.0);
  img.colour.resize(N);
  img.metal.assign(N, 0);
#pragma omp parallel for schedule(dynamic, 8)
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector3d rc((u - cam.cx) / cam.fx, (v - cam.cy) / cam.fy, 1.0);
      const Eigen::Vector3d rw = cam.world_from_camera * rc;
      SceneHit hit;
      if (!castRay(scene, cam.eye, rw, hit)) continue;
      const double cosi = std::abs(hit.hit.normal.dot(rw.normalized()));
      if (cosi < kMinIncidenceCos) continue;
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      img.depth[i] = hit.hit.t;  // rc.z == 1, so t is the depth
      img.cosi[i] = cosi;
      img.metal[i] = hit.metal;
      Rgb a = hit.albedo;
      if (!scene.markers.empty()) {
        const Eigen::Vector3d q = cam.eye + hit.hit.t * rw;
        for (const Marker& m : scene.markers)
          if (hit.hit.normal.dot(m.up) > m.min_facing && onMarker(m, q)) a = m.albedo;
      }
      const double shade = 0.3 + 0.7 * cosi;
      img.colour[i] = Rgb{static_cast<std::uint8_t>(a.r * shade), static_cast<std::uint8_t>(a.g * shade),
                          static_cast<std::uint8_t>(a.b * shade)};
    }
  }
  return img;
}

// Noise, flying pixels, outliers and the switched artefacts in one seeded pass,
// so a seed repeats exactly.
std::vector<double> addSensorEffects(const CleanImage& img, int W, int H, const SimParams& params) {
  const SensorModel model = makeSensorModel(params.sensor);
  std::mt19937_64 rng(params.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::vector<double>& depth = img.depth;
  std::vector<double> noisy = depth;
  if (!model.noisy) return noisy;
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double z = depth[i];
      if (!std::isfinite(z)) continue;
      const double lost = dropoutChance(params, img.cosi[i], img.metal[i] != 0);
      if (lost > 0 && uni(rng) < lost) {
        noisy[i] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      double zn = z;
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
      if (params.disparity_steps) zn = quantiseKinectDepth(zn);
      noisy[i] = zn;
    }
  }
  return noisy;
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

PointCloud renderCloud(const Scene& scene, const Camera& cam, const SimParams& params) {
  CleanImage img = renderClean(scene, cam);
  const int W = cam.width, H = cam.height;
  if (params.correlation_window_px > 0) smearDepthByWindow(img.depth, W, H, params.correlation_window_px);
  const std::vector<double> noisy = addSensorEffects(img, W, H, params);
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(W);
  cloud.height = static_cast<std::uint32_t>(H);
  cloud.points.assign(noisy.size(), Eigen::Vector3f(kNaN, kNaN, kNaN));
  cloud.colors.assign(noisy.size(), Rgb{});
  for (int v = 0; v < H; ++v) {
    for (int u = 0; u < W; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * W + u;
      const double z = noisy[i];
      if (!std::isfinite(z) || z <= 0) continue;
      cloud.points[i] = Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx * z),
                                        static_cast<float>((v - cam.cy) / cam.fy * z), static_cast<float>(z));
      cloud.colors[i] = img.colour[i];
    }
  }
  return cloud;
}

Truth truthFor(const Scene& scene, const std::vector<Camera>& cams) {
  Truth truth;
  truth.scene = scene.name;
  for (const auto& e : scene.edges) truth.edges.push_back(truthOf(scene, cams, e));
  for (const auto& c : scene.curves) {
    TruthCurve tc;
    tc.center = c.center;
    tc.axis = c.axis;
    tc.radius = c.radius;
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      tc.points.push_back(c.points[k]);
      tc.visible.push_back(seesBoth(scene, cams, c.points[k] + 0.004 * c.u0[k] + 0.0005 * c.n0[k], c.n0[k],
                                    c.points[k] + 0.004 * c.u1[k] + 0.0005 * c.n1[k], c.n1[k]));
    }
    truth.curves.push_back(tc);
  }
  for (const auto& c : scene.corners) {
    TruthCorner tc;
    tc.point = c;
    for (const Camera& cam : cams) tc.visible = tc.visible || projects(cam, cam.toCamera(c));
    truth.corners.push_back(tc);
  }
  for (const Marker& m : scene.markers) truth.paths.push_back(m.centreline);
  return truth;
}

Truth truthInCamera(Truth truth, const Camera& cam) {
  const Eigen::Matrix3d R = cam.world_from_camera.transpose();
  for (auto& e : truth.edges)
    for (Eigen::Vector3d* p : {&e.p0, &e.p1, &e.full_p0, &e.full_p1}) *p = cam.toCamera(*p);
  for (auto& c : truth.curves) {
    c.center = cam.toCamera(c.center);
    c.axis = R * c.axis;
    for (auto& p : c.points) p = cam.toCamera(p);
  }
  for (auto& c : truth.corners) c.point = cam.toCamera(c.point);
  for (auto& path : truth.paths)
    for (auto& p : path) p = cam.toCamera(p);
  return truth;
}

SimOutput simulate(const std::string& scene_name, const SimParams& params) {
  const Scene scene = makeScene(scene_name, params);
  return simulate(scene, params, makeCamera(params, scene));
}

SimOutput simulate(const Scene& scene, const SimParams& params, const Camera& camera) {
  SimOutput out;
  out.camera = camera;
  out.cloud = renderCloud(scene, out.camera, params);
  out.truth = truthInCamera(truthFor(scene, {out.camera}), out.camera);
  return out;
}

std::string formatTruthFile(const Truth& truth) {
  std::ostringstream s;
  s << "# seamline truth v1\n# scene: " << truth.scene << "\n# frame: " << truth.frame << "\n"
    << "# edge x0 y0 z0 x1 y1 z1 concave seam visible_fraction joint gap high_low weld_metal tacks   (the visible "
       "part)\n"
    << "# corner x y z visible\n";
  char buf[256];
  for (const auto& e : truth.edges) {
    std::snprintf(buf, sizeof buf, "edge %.6f %.6f %.6f %.6f %.6f %.6f %d %d %.3f %s %.6f %.6f %.6f %d\n", e.p0.x(),
                  e.p0.y(), e.p0.z(), e.p1.x(), e.p1.y(), e.p1.z(), e.concave ? 1 : 0, e.seam ? 1 : 0,
                  e.visible_fraction, enumName(e.joint), e.gap, e.high_low, e.weld_metal, e.tacks);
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
    if (line.rfind("# frame:", 0) == 0) {
      std::istringstream(line.substr(8)) >> t.frame;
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
      std::string joint;
      if (ls >> joint) {
        const auto kind = parseEnum<JointKind>(joint);
        ls >> e.gap >> e.high_low >> e.weld_metal >> e.tacks;
        if (!kind || !ls) throw Error("'" + path + "': bad edge row: " + line);
        e.joint = *kind;
      }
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
