# Seamline configuration. Every tunable parameter, with its units.
# Lengths are metres, angles degrees. A file given with --config is read over
# the defaults (config/default.yaml): it only needs the keys it changes.
# Unknown keys are reported; values outside a key's limits are errors.

passthrough:                  # step 2: keep only the workpiece
  enabled: true
  x: [-.inf, .inf]            # m; limits in the cloud's frame
  y: [-.inf, .inf]            # m
  z: [-.inf, .inf]            # m
  max_range: .inf             # m; distance from the sensor origin (the depth clip)

planes:                       # step 3: RANSAC planes on a voxel subsample, one full-resolution pass
  voxel_size: 0.0             # m; hypotheses are scored on voxel centroids; 0 = from the data: 5 mm, or two scan lines where they are farther apart
  distance_threshold: 0.005   # m; inlier distance to the plane (about 3 sigma of the sensor noise)
  normal_tolerance_deg: 30.0  # deg; a voxel's local normal must agree with the plane (90 = off)
  hypotheses: 300             # plane hypotheses per extracted plane
  score_samples: 4000         # voxels each hypothesis is scored on before the full count
  sample_radius: 0.06         # m; the three points of a hypothesis lie this close together
  min_area: 0.002             # m^2; a smaller best plane ends the search (0.002 = 45 x 45 mm)
  max_planes: 30
  min_remaining_fraction: 0.0 # also stop when fewer voxels than this fraction remain
  refine_iterations: 3        # least-squares refits of each plane's inliers
  seed: 42                    # random seed: the same seed gives the same result

outliers:                     # step 3's outlier removal, as connectivity on the voxel grid
  enabled: true
  min_component_area: 0.0005  # m^2; inlier patches smaller than this leave the plane

merge:                        # step 4: one surface sliced by noise into parallel planes
  enabled: true
  max_angle_deg: 5.0          # deg; angle between the normals
  max_distance: 0.012         # m; distance between the planes, measured at their centroids
  min_overlap: 0.2            # fraction of the smaller plane's footprint the bigger one covers
  refit: true                 # refit the union (true) or keep the biggest plane (false)

adjacency:                    # step 7: which planes touch
  method: points              # points | kf | both (either rule) | all (both rules must hold)
  kf: 0.6                     # the paper's factor (0.55 - 0.7), for kf, both and all
  near_distance: 0.0          # m; points this close to a line count as touching it; 0 = three voxels
  min_points: 0               # voxels of each plane near the line; 0 = as many as cover 200 mm^2 (8 of 5 mm), at least 3
  max_fill: 0.03              # m; beyond near_distance, planes touch only through surface in their corner (weld metal, a root radius: fillet legs and radii up to about 25 mm), up to this far from their line; free space joins nothing; also the biggest weld metal taken out of the planes

lines:                        # steps 6 and 9, and duplicate suppression
  min_plane_angle_deg: 20.0   # deg; planes closer to parallel than this give no line
  min_length: 0.02            # m
  max_gap: 0.0                # m; a gap this long along a line splits it into two segments; 0 = three voxels or three scan lines
  duplicate_angle_deg: 3.0    # deg
  duplicate_distance: 0.01    # m
  max_root_opening: 0.01      # m; butt joints: two plates side by side at most this far apart (root openings 0-6 mm, 10 mm on a backing bar); a plane with such a gap across it is two plates
  lap_min_step: 0.003         # m; a step between plates side by side beyond this is a lap; within it a butt joint's high-low (codes accept up to 10 % of the plate, at most 3 mm)
  lap_max_step: 0.025         # m; a lap's upper plate is at most this thick (a block on a plate is a T joint)

corners:                      # method D: where three adjacent planes meet
  enabled: true
  max_distance: 0.03          # m; distance from the corner to each of its three lines
  min_angle_deg: 30.0         # deg; each pair of the three planes at least this far from parallel

cylinders:                    # pipes and round bars beside the planes, and their curved seams with the planes
  enabled: true
  min_radius: 0.005           # m
  max_radius: 0.15            # m; larger ones are told from planes badly at the sensor's noise
  min_area: 0.002             # m^2; surface with points that a cylinder needs
  hypotheses: 400             # axis hypotheses per cylinder found
  normal_tolerance_deg: 25.0  # deg; a voxel's local normal against the cylinder's there
  max_cylinders: 8
  curve_step: 0.005           # m; samples of a curved seam (pipe to plate) this far apart

viewpoint:                    # the side of each plane that is free space (for concave/convex)
  from_file: true             # use each cloud's VIEWPOINT (its sensor origin); an origin inside the cloud is a world frame: sides from the data
  position: [0.0, 0.0, 0.0]   # m; the sensor, used when from_file is false; [0, 0, 0] = unknown: sides from the data

seam:                         # colour-marked seams (extract-seam): segmentation, ordering, spline
  color_space: hsv            # hsv | rgb
  hue: [160, 180]             # OpenCV 8-bit hue 0-179 (180 = 0); min > max wraps around red. The thesis' red
  sat: [100, 255]             # 0-255 (green: hue [30, 50], sat [80, 255]; blue: hue [110, 120], sat [110, 255])
  val: [0, 255]               # 0-255; the thesis left value open
  red: [150, 255]             # per-channel limits, used when color_space is rgb
  green: [0, 90]
  blue: [0, 90]
  clip_distance: 0.0          # m; distance from the sensor beyond which points are background (0 = off)
  min_blob_points: 30         # colour blobs with fewer points are speckle
  blob_gap_px: 3              # px; organized clouds: marked pixels this close are one blob (a butt gap splits a stroke)
  blob: 0                     # which blob is the seam: 0 = the largest, 1 = the second, ...
  voxel_size: 0.002           # m; nodes of the ordering graph
  link_distance: 0.005        # m; the graph links nodes this close
  knot_spacing: 0.01          # m; path length between spline knots (cubic B-spline)
  smoothing: 0.0              # penalty on the second differences; 0 = chosen by cross-validation
  points: 100                 # path samples (when step is 0)
  step: 0.0                   # m; sample at a fixed arc-length step instead
  normal_radius: 0.01         # m; the surface around a path point that gives its normal

sim:                          # the simulator: seamline-cli generate, tests, benchmarks
  sensor: kinect              # kinect | d435 | ideal | line_scanner (scan lines 3 pixels apart, 1.5 mm noise)
  width: 640                  # px
  height: 480                 # px
  focal_px: 0.0               # px; 0 = the sensor's own (525 Kinect, 462 D435 at 640 px)
  distance: 0.75              # m; camera to part distance
  azimuth_deg: 20.0           # deg; camera around the part, from the side its seams face
  elevation_deg: 55.0         # deg; camera above the table plane
  tilt_deg: 0.0               # deg; the pipe scene: the pipe's tilt from the plate's normal
  table: true                 # a table under the part that fills the frame
  flying_pixel_rate: 0.3      # fraction of depth-edge pixels given a mixed depth
  outlier_rate: 0.0005        # fraction of pixels with a random depth
  marker: red                 # marker colour of the marked scenes (butt, usweep, tube, loop, vgroove)
  seed: 1
  open_seconds: 0.0           # s; the simulated sensor takes this long to open, as a real device does (USB and firmware start: 1-2 s)
  plate_thickness: 0.0        # m; 0 = the scene's own (tjoint web 10 mm, buttjoint and lapjoint 8 mm, bevel 25 mm)
  weld: none                  # weld metal at the fillet and lap roots (tjoint, squaretube, lapjoint, tubepipe): none | bead (a root pass) | tacks | fillet (a finished fillet weld)
  weld_size: 0.008            # m; the weld metal's leg: how far it reaches along each face from the root
  tack_length: 0.02           # m; one tack weld, end to end (shops: 10-30 mm)
  tack_pitch: 0.1             # m; between tack centres (shops: 100-300 mm)
  root_radius: 0.0            # m; tjoint: a rolled section's concave radius at the roots (5-15 mm; 0 = sharp)
  root_gap: 0.0               # m; buttjoint: the gap between the plates (0-4 mm); tjoint: the web stands this far above the base
  high_low: 0.0               # m; buttjoint: the second plate's top this much higher (misalignment)
  bevel_deg: 45.0             # deg; bevel: the bevel's angle from the vertical (30-45: V and half-V preparations)
  turn_deg: 0.0               # deg; tubepipe: the square tube's turn about the vertical
  corner_radius: 0.008        # m; tubepipe: the square tube's outer corner radius (EN 10219 hollow sections: 1.6-2.4 times the wall)
  wall_height: 0.018          # m; tjointwall: the wall's height above the base plate, 30 mm beside the web
  views: 1                    # captures of the part from this many sensor poses, each in the world frame with its pose as VIEWPOINT
  view_step_deg: 0.0          # deg; azimuth between the poses; 0 = evenly around (360 / views)
  disparity_steps: false      # Kinect v1: disparity in 1/8 pixel (580 px, 75 mm baseline), depth steps of 2.9e-3 z^2 (1.4 mm at 0.7 m)
  correlation_window_px: 0    # px; block matching: the depth is the mean disparity of this window, smearing edges (0 = off; Kinect v1 about 9)
  specular_cone_deg: 0.0      # deg; bright metal seen within this angle of its normal (the mirror direction) returns little (0 = off)
  specular_dropout: 0.9       # fraction of those returns lost
  grazing_holes_deg: 0.0      # deg; D435: holes from this incidence angle, growing to none returned at 81 deg (0 = off)

torch:                        # the welding torch: its shape in the workbench and the clearance check (poses)
  tip_distance: 0.015         # m; the gas nozzle's front from the tool centre point (MIG/MAG contact tip to work: 12-20 mm)
  nozzle_radius: 0.009        # m; the gas nozzle's outer radius (nozzles: 16-22 mm across)
  nozzle_length: 0.04         # m; the gas nozzle, a cylinder along the tool axis
  body_radius: 0.02           # m; the body, a cone from the nozzle's back widening to this radius (necks: 35-45 mm across)
  body_length: 0.12           # m; the cone's length along the tool axis
  clearance: 0.005            # m; a pose whose torch comes closer than this to the cloud is flagged
  seam_radius: 0.025          # m; points this close to the tool centre point are the seam's own (its plates and weld metal at the root): left out of the check
  work_limits: [-45.0, 45.0]  # deg; the work angles a clearing suggestion may use
  travel_limits: [-30.0, 30.0] # deg; the travel angles a clearing suggestion may use
