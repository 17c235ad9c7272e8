# pcl_grasp::io: the file readers and writers (PCD, PLY, OBJ, STL, OFF, TSV, JSON), the dataset
# manifest, the one-call object loader and the frame loader (loadScene). Above filters because
# meshes are sampled on load.
pcl_grasp_add_module(io
  SOURCES
    src/dataset_manifest.cpp
    src/file_format.cpp
    src/geometry_reader.cpp
    src/json_reader.cpp
    src/load_options.cpp
    src/mesh_loader.cpp
    src/obj_reader.cpp
    src/object_loader.cpp
    src/off_reader.cpp
    src/pcd_reader.cpp
    src/ply_reader.cpp
    src/ply_writer.cpp
    src/reader_detail.cpp
    src/scene_loader.cpp
    src/stl_reader.cpp
    src/tsv_table.cpp
  DEPENDS pcl_grasp_filters pcl_grasp_core)
