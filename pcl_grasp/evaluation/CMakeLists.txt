# pcl_grasp::evaluation: grasps of whole datasets run through the pipeline and checked against
# each object's mesh (GraspQuality), with their Markdown and JSON report; whole frames judged
# against their per-point labels (evaluateSceneFrame).
pcl_grasp_add_module(evaluation
  SOURCES
    src/grasp_evaluation.cpp
    src/grasp_evaluation_report.cpp
    src/scene_evaluation.cpp
    src/scene_evaluation_report.cpp
  DEPENDS pcl_grasp_pipeline pcl_grasp_segmentation pcl_grasp_grasping pcl_grasp_classifiers pcl_grasp_features
          pcl_grasp_io pcl_grasp_core)
