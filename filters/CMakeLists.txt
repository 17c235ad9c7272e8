# pcl_grasp::filters: mesh sampling, the virtual scanner, hidden-point removal (and a scanner made
# of it, with Kinect-like noise), upright and principal-axes alignment, and the pipeline's filter
# stages around PCL's CropBox, VoxelGrid and StatisticalOutlierRemoval, and our
# VoxelNeighbourOutlierRemoval.
pcl_grasp_add_module(filters
  SOURCES
    src/alignment_stage.cpp
    src/filter_stages.cpp
    src/hidden_point_removal.cpp
    src/hidden_point_removal_scanner.cpp
    src/kinect_depth_noise.cpp
    src/mesh_sampler.cpp
    src/outlier_removal_stage.cpp
    src/pcl_filter_stage.cpp
    src/principal_axes_alignment.cpp
    src/upright_alignment.cpp
    src/virtual_scanner.cpp
    src/voxel_grid_stage.cpp
    src/voxel_neighbour_outlier_removal.cpp
    src/voxel_neighbour_outlier_removal_stage.cpp
  DEPENDS pcl_grasp_core)
