# pcl_grasp::features: the 14-value shape signature's estimators, and the signature plugins (ours,
# ESF, VFH).
pcl_grasp_add_module(features
  SOURCES
    src/axis_ratio_estimation.cpp
    src/concatenated_signature_estimator.cpp
    src/cylinder_handle_estimation.cpp
    src/esf_signature_estimator.cpp
    src/hough_handle_estimation.cpp
    src/projected_circle_fit.cpp
    src/projected_ends.cpp
    src/projected_rectangle_fit.cpp
    src/radial_profile_estimation.cpp
    src/radial_profile_signature_estimator.cpp
    src/shape_signature.cpp
    src/shape_signature_estimation.cpp
    src/shape_signature_estimator.cpp
    src/signature_registry.cpp
    src/taper_estimation.cpp
    src/vfh_signature_estimator.cpp
  DEPENDS pcl_grasp_core ${OpenCV_LIBS})
target_include_directories(pcl_grasp_features SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
