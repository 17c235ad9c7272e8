# pcl_grasp::segmentation: from a whole depth-camera frame to the objects on the table, on PCL's
# own algorithms: the table plane (integral-image normals and organized multi-plane segmentation,
# or RANSAC), the points above its hull (polygonal prism) and their clusters (organized connected
# components, or Euclidean clustering), and the table frame each object is classified in.
pcl_grasp_add_module(segmentation
  SOURCES
    src/table_frame.cpp
    src/table_plane_segmentation.cpp
    src/tabletop_object_extraction.cpp
  DEPENDS pcl_grasp_core)
