# pcl_grasp::synthetic: generated household objects (mugs, bottles, plates, ...) as triangle meshes,
# for tests, the demo and training data.
pcl_grasp_add_module(synthetic
  SOURCES
    src/household_objects.cpp
    src/lathe.cpp
    src/primitives.cpp
    src/torus.cpp
  DEPENDS pcl_grasp_core)
