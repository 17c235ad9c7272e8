# libsvm from Debian's libsvm-dev: /usr/include/libsvm/svm.h, libsvm.so.
find_path(LIBSVM_INCLUDE_DIR NAMES libsvm/svm.h REQUIRED)
find_library(LIBSVM_LIBRARY NAMES svm REQUIRED)

file(GLOB classifier_sources CONFIGURE_DEPENDS src/*.cpp)
if(classifier_sources)
  pcl_grasp_add_module(classifiers SOURCES ${classifier_sources}
                       DEPENDS pcl_grasp_features pcl_grasp_io pcl_grasp_filters pcl_grasp_core)
  target_include_directories(pcl_grasp_classifiers SYSTEM PRIVATE ${LIBSVM_INCLUDE_DIR})
  target_link_libraries(pcl_grasp_classifiers PRIVATE ${LIBSVM_LIBRARY})
endif()
