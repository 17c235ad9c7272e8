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
  # Drop flying pixels at depth edges and isolated specks: a point is removed when the 3x3x3
  # cells of the voxel grid around its own hold fewer than min_block_points points (a flat
  # surface fills at least 9 of them, a straight line of cells 3 to 7, a lone speck 1).
  # 5 (scripts/compare_outlier_filters.py): on the 38 real Kinect segments after the voxel grid it
  # removes 0.5% of the points, 6 and 7 remove 1.3% and 2.9% (StatisticalOutlierRemoval, mean_k
  # 20 and 2 sd, removed 3.8%, of which 12% are among the 0.5%), at 0.6 instead of 21 ms of CPU
  # per 10k-point view (bench_filters), with the same classes as StatisticalOutlierRemoval but
  # for two mugs whose handle is hidden (mug here, bottle with it). On the 255 real PrimeSense
  # views: 0.9% removed (SOR 4.1%). The bundle was trained with these two filters in front of
  # every view (pcl_grasp_train --filters models/default/pipeline.yaml; metadata.yaml).
  - type: voxel_neighbour_outlier_removal
    cell_size_m: 0.003
    min_block_points: 5

# What the bundle was trained with (alignForSignature): stood upright on +Z, centred, with the
# principal horizontal axis along +X.
alignment:
  up: [0, 0, 1]
  normalize_yaw: true
  centre: bounding_box

# The signature the bundle was trained on (a different one is a ModelError on load): the paper's
# 14 values and the 9 of the radial profile (docs/features.md), which tells the turned shapes of
# bottles, plates and mugs from boxes, fruit and toys.
signature: ours+profile

# The bundle folder, relative to this file.
model: .

# The bundle's rejection margin was chosen by cross-validation on the dev "other" objects
# (metadata.yaml: rejection_calibration); below it the object is "unknown". Uncomment to override
# (higher: more "unknown").
# rejection_margin: -0.5

# Uncomment to change the most points a cloud may have (larger ones are refused; default 10 million).
# max_input_points: 10000000

# Grasp strategies per class, tried in order (the first feasible wins), and the gripper (m).
# A bottle too wide for the gripper (a wide tin, or a bowl taken for a bottle) gets the rim grasp.
# An "unknown" object gets the side grasp, which needs no class, or where it is too wide for the
# gripper (a wide tin, a pan) the rim grasp; unknown: [] gives it none.
grasp:
  strategies:
    bottle: [bottle_side, plate_rim]
    plate: [plate_rim, bottle_side]
    mug: [mug_handle, hough_handle, bottle_side]
    unknown: [bottle_side, plate_rim]
  gripper:
    max_opening: 0.085
    finger_depth: 0.04
    finger_width: 0.02
    palm_width: 0.12
    palm_depth: 0.06

# Whole frames (ScenePipeline, pcl_grasp_classify --scene; docs/scenes.md has every key): how the
# table and the objects on it are found in a depth camera's frame, how their grasps are checked
# against the scene, and the object pipeline each object goes through.
scene:
  table:
    # The table's expected up in the frame: a Kinect or RealSense driver's camera frame has +Y
    # down. Planes more than max_tilt_deg from it (walls) are not tables. ~: any plane facing the
    # camera.
    up: [0, -1, 0]
    max_tilt_deg: 45
  objects:
    # Points between these heights above the table's hull are objects' (m); points closer than
    # cluster_tolerance_m are one object (an open bowl's inside and outside join across its rim;
    # objects standing closer are reported as one).
    min_height_m: 0.01
    max_height_m: 0.5
    cluster_tolerance_m: 0.035
    min_cluster_points: 500
    max_objects: 16
  collision:
    # Grasps whose fingers or palm, swept from the pre-grasp pose, reach below the table or hold
    # min_points of another object's (or the clutter's) points are rejected.
    enabled: true
    tolerance_m: 0.003
    min_points: 3
  # For a frame's objects these keys replace the file's own: the same filters (the bundle was
  # trained with them); no Hough fallback for a mug whose handle is not visible (46 ms a call).
  pipeline:
    filters:
      - type: voxel_grid
        leaf_size_m: 0.003
        min_points_per_voxel: 1
      - type: voxel_neighbour_outlier_removal
        cell_size_m: 0.003
        min_block_points: 5
    grasp:
      strategies:
        bottle: [bottle_side, plate_rim]
        plate: [plate_rim, bottle_side]
        mug: [mug_handle, bottle_side]
        unknown: [bottle_side, plate_rim]
      gripper:
        max_opening: 0.085
        finger_depth: 0.04
        finger_width: 0.02
        palm_width: 0.12
        palm_depth: 0.06
