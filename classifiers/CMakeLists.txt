# pcl_grasp::classifiers: one-vs-rest SVMs (libsvm), model bundles, dataset views and splits, and
# the evaluation protocols.
# libsvm from Debian's libsvm-dev: /usr/include/libsvm/svm.h, libsvm.so.
find_path(LIBSVM_INCLUDE_DIR NAMES libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)

pcl_grasp_add_module(classifiers
  SOURCES
    src/classification_metrics.cpp
    src/cross_validation.cpp
    src/dataset_split.cpp
    src/dataset_views.cpp
    src/evaluation_protocol.cpp
    src/feature_scaling.cpp
    src/feature_table.cpp
    src/handle_visibility.cpp
    src/libsvm_model_file.cpp
    src/model_bundle.cpp
    src/object_views.cpp
    src/one_vs_rest_svm.cpp
    src/prediction.cpp
    src/real_data_protocol.cpp
    src/real_segments.cpp
    src/rejection_calibration.cpp
    src/svm_parameters.cpp
    src/synthetic_training_set.cpp
    src/text_format.cpp
  DEPENDS pcl_grasp_features pcl_grasp_io pcl_grasp_synthetic pcl_grasp_filters pcl_grasp_core)
target_include_directories(pcl_grasp_classifiers SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
# PUBLIC, though only this library calls libsvm: PCL's libpcl_ml exports a copy of libsvm with the
# same function names and another svm_model layout (no sv_indices). A program that loads
# libpcl_ml before libsvm.so (a clang build, which links every PCL library it is given, now that
# PCL's segmentation component brings ml) gets PCL's svm_load_model and svm_train; libsvm on every
# consumer's link line, right after this library and before PCL's, keeps libsvm's in front.
target_link_libraries(pcl_grasp_classifiers PUBLIC ${LIBSVM_LIBRARY})
