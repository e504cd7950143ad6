# Profile for a D435-class camera 0.25-0.45 m from the part (depth noise ~0.3-0.6 mm).
# Finer voxels and a tighter threshold resolve narrow faces such as the 12-15 mm
# bevels of a V groove, which the Kinect defaults (5 mm threshold) cannot separate.
# Use: seamline-cli detect-edges CLOUD -o LINES --config config/d435-close-range.yaml
planes:
  voxel_size: 0.003          # m
  distance_threshold: 0.002  # m, about 3 sigma of the D435 noise at 0.4 m
  min_area: 0.001            # m^2
  sample_radius: 0.04        # m
adjacency:
  near_distance: 0.01        # m
  min_points: 8              # voxels; set here: derived from 3 mm voxels it would be 22
lines:
  max_gap: 0.015             # m; set here: derived from 3 mm voxels it would be 9 mm
