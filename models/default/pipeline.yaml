# The pipeline that goes with the bundle in this folder (see docs/pipeline.md for every key).
# Input: one segmented object, in metres, in a frame whose +Z is the table's normal (up).

# Run in order before the alignment. Defaults chosen for a depth camera (RealSense/Kinect class)
# looking at a household object from 0.5-1.5 m:
filters:
  # Even out the density (the near side of a view is much denser than the far side) and bound
  # the cost: 3 mm is below the ~5 mm features the signature needs (a handle's tube, a rim).
  - type: voxel_grid
    leaf_size_m: 0.003
    min_points_per_voxel: 1
  # Drop flying pixels at depth edges: a point whose mean distance to its 20 nearest neighbours
  # is more than 2 standard deviations above the cloud's mean is removed.
  - type: outlier_removal
    mean_k: 20
    stddev_multiplier: 2.0

# What the bundle was trained with (alignForSignature): stood upright on +Z, centred, with the
# principal horizontal axis along +X.
alignment:
  up: [0, 0, 1]
  normalize_yaw: true
  centre: bounding_box

# The signature the bundle was trained on (a different one is a ModelError on load).
signature: ours

# The bundle folder, relative to this file.
model: .

# Uncomment to override the bundle's rejection margin (below it the object is "unknown").
# rejection_margin: -0.5

# Uncomment to change the most points a cloud may have (larger ones are refused; default 10 million).
# max_input_points: 10000000

# Grasp strategies per class, tried in order (the first feasible wins), and the gripper (m).
grasp:
  strategies:
    bottle: [bottle_side]
    plate: [plate_rim, bottle_side]
    mug: [mug_handle, hough_handle, bottle_side]
    unknown: [bottle_side]
  gripper:
    max_opening: 0.085
    finger_depth: 0.04
    finger_width: 0.02
    palm_width: 0.12
    palm_depth: 0.06
