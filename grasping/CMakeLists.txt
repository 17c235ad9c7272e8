# pcl_grasp::grasping: the Grasp value, the gripper model, one estimator per class, the planner and
# the grasp checkers (GraspQuality against a mesh, SceneCollisionCheck against a scene) and the
# gripper's boxes (GripperShape).
pcl_grasp_add_module(grasping
  SOURCES
    src/bottle_grasp.cpp
    src/grasp.cpp
    src/grasp_estimator_registry.cpp
    src/grasp_planner.cpp
    src/grasp_quality.cpp
    src/gripper_model.cpp
    src/gripper_shape.cpp
    src/hough_handle_grasp.cpp
    src/mug_handle_grasp.cpp
    src/plate_rim_grasp.cpp
    src/scene_collision_check.cpp
  DEPENDS pcl_grasp_features pcl_grasp_core)
