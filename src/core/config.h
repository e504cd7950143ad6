#pragma once
// Every tunable parameter, as plain structs with documented units. The defaults
// here are the values of config/default.yaml (a test keeps the two equal).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace seamline {

struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool contains(double v) const { return v >= min && v <= max; }
  bool operator==(const Range& o) const { return min == o.min && max == o.max; }
  bool operator!=(const Range& o) const { return !(*this == o); }
};

// The choices of the config, with their names in the YAML (and on the command line).
enum class AdjacencyMethod { Points, Kf, Both, All };
enum class ColorSpace { Hsv, Rgb };
enum class SensorKind { Kinect, D435, Ideal, LineScanner };
enum class MarkerColour { Red, Green, Blue, Gold };
enum class WeldKind { None, Bead, Tacks, Fillet };

// Name tables, in the order of the enumerators.
template <class E> struct EnumNames;
template <> struct EnumNames<AdjacencyMethod> {
  static constexpr std::array<const char*, 4> names{"points", "kf", "both", "all"};
};
template <> struct EnumNames<ColorSpace> { static constexpr std::array<const char*, 2> names{"hsv", "rgb"}; };
template <> struct EnumNames<SensorKind> {
  static constexpr std::array<const char*, 4> names{"kinect", "d435", "ideal", "line_scanner"};
};
template <> struct EnumNames<MarkerColour> {
  static constexpr std::array<const char*, 4> names{"red", "green", "blue", "gold"};
};
template <> struct EnumNames<WeldKind> {
  static constexpr std::array<const char*, 4> names{"none", "bead", "tacks", "fillet"};
};

template <class E> const char* enumName(E e) { return EnumNames<E>::names[static_cast<std::size_t>(e)]; }
template <class E> std::optional<E> parseEnum(const std::string& text) {
  for (std::size_t i = 0; i < EnumNames<E>::names.size(); ++i)
    if (text == EnumNames<E>::names[i]) return static_cast<E>(i);
  return std::nullopt;
}
// "points, kf, both or all"
template <class E> std::string enumChoices() {
  std::string s;
  const auto& n = EnumNames<E>::names;
  for (std::size_t i = 0; i < n.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == n.size() ? " or " : ", ")) + std::string(n[i]);
  return s;
}

// Step 2 of method A: keep only the workpiece.
struct PassThroughParams {
  bool enabled = true;
  Range x, y, z;                                               // m, in the cloud's frame
  double max_range = std::numeric_limits<double>::infinity();  // m from the sensor origin (depth clip)
};

// Step 3: planes by RANSAC on a voxel subsample, with one full-resolution pass.
struct PlaneParams {
  double voxel_size = 0.0;  // m; hypotheses are scored on voxel centroids; 0 = from the data (5 mm or two scan lines)
  double distance_threshold = 0.005;   // m; a point is an inlier within this of the plane
  double normal_tolerance_deg = 30.0;  // deg; a voxel's local normal must agree (90 = off)
  int hypotheses = 300;                // plane hypotheses per extracted plane
  int score_samples = 4000;            // voxels scored per hypothesis before the full count
  double sample_radius = 0.06;         // m; the 3 points of a hypothesis lie this close
  double min_area = 0.002;             // m^2; smaller planes end the search
  int max_planes = 30;
  double min_remaining_fraction = 0.0;  // also stop when fewer voxels than this fraction are left
  int refine_iterations = 3;            // least-squares refits of each plane's inliers
  std::uint64_t seed = 42;
};

// Step 3's outlier removal, done as connectivity on the voxel grid: inlier voxels
// not connected to a component of at least this area leave the plane.
struct OutlierParams {
  bool enabled = true;
  double min_component_area = 0.0005;  // m^2
};

// Step 4: one surface sliced by noise into parallel, coincident planes.
struct MergeParams {
  bool enabled = true;
  double max_angle_deg = 5.0;   // deg between normals
  double max_distance = 0.012;  // m between the planes, measured at their centroids
  double min_overlap = 0.2;     // fraction of the smaller plane's footprint the bigger one covers
  bool refit = true;            // refit the union (true) or keep the biggest plane (false)
};

// Step 7: which planes touch.
struct AdjacencyParams {
  AdjacencyMethod method = AdjacencyMethod::Points;  // either rule (both) or both rules (all) must hold
  double kf = 0.6;                                   // the paper's factor, 0.55-0.7
  double near_distance = 0.0;  // m; points this close to the line count as touching it; 0 = 3 voxels
  int min_points = 0;          // voxels of each plane near the line; 0 = those of 200 mm^2 (8 of 5 mm), at least 3
  double max_fill = 0.03;  // m; farther than near_distance, planes touch only through fill (weld metal, a radius) up to
                           // this from their line
};

// Steps 6, 9 and the duplicate suppression.
struct LineParams {
  double min_plane_angle_deg = 20.0;  // planes closer to parallel than this give no line
  double min_length = 0.02;           // m; a property of the seams, not of the sensor: not derived
  double max_gap = 0.0;  // m; a gap this long along the line splits a segment; 0 = 3 voxels or 3 scan lines
  double duplicate_angle_deg = 3.0;
  double duplicate_distance = 0.01;  // m
  double max_root_opening = 0.01;  // m; butt joints: plates side by side at most this far apart (root openings 0-6 mm,
                                   // 10 mm on a backing bar)
  double lap_min_step =
      0.003;  // m; a step between side-by-side plates beyond this is a lap, within it a butt joint's high-low
  double lap_max_step = 0.025;  // m; a lap's upper plate is at most this thick (a block on a plate is a T joint)
};

// Method D: a corner where three pairwise adjacent planes meet.
struct CornerParams {
  bool enabled = true;
  double max_distance = 0.03;   // m from the corner to each of its three lines
  double min_angle_deg = 30.0;  // each pair of the three planes at least this far from parallel
};

// Pipes and round bars beside the planes; their seams with the planes are curves.
struct CylinderParams {
  bool enabled = true;
  double min_radius = 0.005;           // m
  double max_radius = 0.15;            // m
  double min_area = 0.002;             // m^2 of the cylinder's surface with points
  int hypotheses = 400;                // per cylinder found
  double normal_tolerance_deg = 25.0;  // a voxel's local normal against the cylinder's at it
  int max_cylinders = 8;
  double curve_step = 0.005;  // m between the samples of a curved seam
};

// Which side of a plane is free space: the side of the sensor.
struct ViewpointParams {
  bool from_file = true;                               // use the cloud file's VIEWPOINT (sensor origin)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, used when from_file is false
};

struct EdgeConfig {
  PassThroughParams passthrough;
  PlaneParams planes;
  OutlierParams outliers;
  MergeParams merge;
  AdjacencyParams adjacency;
  LineParams lines;
  CornerParams corners;
  CylinderParams cylinders;
  ViewpointParams viewpoint;
};

// Colour-marked seams (method B): a marker line segmented by colour, ordered and
// fitted with a smoothing spline.
struct IntRange {
  int min = 0, max = 255;
  bool operator==(const IntRange& o) const { return min == o.min && max == o.max; }
  bool operator!=(const IntRange& o) const { return !(*this == o); }
};

struct SeamParams {
  ColorSpace color_space = ColorSpace::Hsv;
  IntRange hue{160, 180};                             // OpenCV 8-bit H 0-179 (180 = 0); min > max wraps around red
  IntRange sat{100, 255};                             // 0-255
  IntRange val{0, 255};                               // 0-255
  IntRange red{150, 255}, green{0, 90}, blue{0, 90};  // per-channel limits when color_space is rgb
  double clip_distance = 0.0;    // m from the sensor origin; 0 = no clip (the thesis: 0.29 m, 0.49 m)
  int min_blob_points = 30;      // smaller colour blobs are speckle
  int blob_gap_px = 3;           // organized clouds: marked pixels this close are one blob (a butt gap splits a stroke)
  int blob = 0;                  // which blob to keep: 0 = the largest, 1 = the second, ...
  double voxel_size = 0.002;     // m; the ordering graph's nodes
  double link_distance = 0.005;  // m; graph edges between nodes this close
  double knot_spacing = 0.01;    // m of path between spline knots
  double smoothing = 0.0;        // penalty weight; 0 = chosen from the data by generalised cross-validation
  int points = 100;              // samples of the path; used when step is 0
  double step = 0.0;             // m; sample at this arc-length step instead
  double normal_radius = 0.01;   // m; unmarked surface around a point that gives its normal
};

// The simulator (seamline-cli generate and the tests).
struct SimParams {
  SensorKind sensor = SensorKind::Kinect;   // ideal: no noise; line_scanner: rows 3x sparser, 1.5 mm noise
  int width = 640;                          // px
  int height = 480;                         // px
  double focal_px = 0.0;                    // px; 0 = the sensor's (525 Kinect, 462 D435) scaled to width
  double distance = 0.75;                   // m from the camera to the part
  double azimuth_deg = 20.0;                // camera around the part's vertical axis
  double elevation_deg = 55.0;              // camera above the part's top plane
  double tilt_deg = 0.0;                    // the pipe scene: the pipe's tilt from the plate's normal
  bool table = true;                        // a table under the part that fills the frame
  double flying_pixel_rate = 0.3;           // fraction of depth-edge pixels given a mixed depth
  double outlier_rate = 0.0005;             // fraction of pixels with a random depth
  MarkerColour marker = MarkerColour::Red;  // marker colour of the marked scenes
  std::uint64_t seed = 1;
  double open_seconds = 0.0;  // s; the simulated sensor takes this long to open, as a real one's 1-2 s
  // Real parts (docs/simulator.md): the scene's plates, its weld metal and fit-up.
  double plate_thickness = 0.0;  // m; 0 = the scene's own (tjoint web 10 mm, buttjoint and lapjoint 8 mm, bevel 25 mm)
  WeldKind weld = WeldKind::None;  // weld metal at the fillet and lap roots (tjoint, squaretube, lapjoint, tubepipe)
  double weld_size = 0.008;        // m; how far the weld metal reaches along each face from the root (the leg)
  double tack_length = 0.02;       // m; one tack weld, end to end
  double tack_pitch = 0.1;         // m; between tack centres
  double root_radius = 0.0;        // m; tjoint: a rolled section's concave radius at the roots (0 = sharp)
  double root_gap = 0.0;    // m; buttjoint: the gap between the plates; tjoint: the web stands this far above the base
  double high_low = 0.0;    // m; buttjoint: the second plate's top this much higher
  double bevel_deg = 45.0;  // deg; bevel: the bevel's angle from the vertical
  double turn_deg = 0.0;    // deg; tubepipe: the square tube's turn about the vertical
  double corner_radius = 0.008;  // m; tubepipe: the square tube's outer corner radius (EN 10219: 1.6-2.4 x the wall)
  double wall_height = 0.018;    // m; tjointwall: the wall's height above the base plate
  int views = 1;                 // captures of the part from this many sensor poses (world frame)
  double view_step_deg = 0.0;    // deg of azimuth between the poses; 0 = evenly around (360 / views)
  // Real sensors' artefacts (all off by default: the scenes of the accuracy table stay as they were).
  bool disparity_steps =
      false;  // Kinect v1: disparity in 1/8 pixel (580 px, 75 mm baseline): depth steps of 2.9e-3 z^2
  int correlation_window_px = 0;   // px; block matching: depth is the mean disparity of this window (0 = off; Kinect 9)
  double specular_cone_deg = 0.0;  // deg; bright metal seen within this of its normal returns little (0 = off)
  double specular_dropout = 0.9;   // fraction of those returns lost
  double grazing_holes_deg = 0.0;  // deg; D435: holes from this incidence up to the 81 deg cut-off (0 = off)
};

// The welding torch as a solid of revolution about the tool z axis, from the
// tool centre point back: a gap of tip_distance, the gas nozzle (a cylinder),
// then the body (a cone widening to body_radius). Drawn at the poses in the
// workbench and used by the clearance check (docs/robot-programs.md).
struct TorchParams {
  double tip_distance = 0.015;   // m; the nozzle's front from the tool centre point (MIG/MAG: 12-20 mm)
  double nozzle_radius = 0.009;  // m; the gas nozzle's outer radius (16-22 mm across)
  double nozzle_length = 0.04;   // m
  double body_radius = 0.02;     // m; the cone's far end (the neck, 35-45 mm across)
  double body_length = 0.12;     // m; the cone, from the nozzle's back
  double clearance = 0.005;      // m; a pose whose torch comes closer than this to the cloud is flagged
  double seam_radius = 0.025;    // m; points this close to the tool centre point are the seam's own: left out
  Range work_limits{-45, 45};    // deg; the work angles a suggestion may use
  Range travel_limits{-30, 30};  // deg; the travel angles a suggestion may use
};

struct Config {
  EdgeConfig edges;
  SimParams sim;
  SeamParams seam;
  TorchParams torch;
};

// The stages of the two pipelines in the order they run. A change of config
// re-runs from the first stage that reads a changed key (config_params.h);
// None: nothing to re-run.
enum class EdgeStage { PassThrough, Planes, Merge, Points, Lines, Corners, None };
enum class SeamStage { Mask, Blobs, Ordering, Spline, Frames, None };

// Loads `path` over `base`. Unknown keys add a warning; a wrong type or an
// impossible value throws Error naming the key.
Config loadConfigFile(const std::string& path, Config base, std::vector<std::string>* warnings);
Config parseConfigText(const std::string& text, const std::string& name, Config base,
                       std::vector<std::string>* warnings);
// Throws Error when values are inconsistent (inverted limits, non-positive sizes).
void validateConfig(const Config& config);
void validateSeamParams(const SeamParams& seam);

}  // namespace seamline
