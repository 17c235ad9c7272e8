// Prints, in hex floats, what the pipeline computes for many inputs (class margins, the grasp's
// position, frame and width, the 14 signature entries): diff the output of two builds to show that
// a speed-up changed no value. Built and run by scripts/value_fingerprint.
//
//   value_fingerprint PIPELINE.yaml [OBJECT_FILE...]
//
// Inputs: every generated kind at 2k, 10k and 30k points, 3 seeds each, turned and shifted, then
// the object files given (e.g. the dataset's real_segments/*.pcd).
#include <pcl_grasp/features/shape_signature_estimator.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/io/object_loader.h>
#include <pcl_grasp/pipeline/pipeline.h>
#include <pcl_grasp/pipeline/pipeline_config.h>
#include <pcl_grasp/synthetic/household_objects.h>
#include <pcl/common/transforms.h>
#include <cstdio>
#include <filesystem>
#include <memory>
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
static void emit(const std::string& name, pcl_grasp::Pipeline<pcl::PointXYZ>& pipeline, const Cloud::ConstPtr& cloud) {
  std::printf("%s", name.c_str());
  try {
    const auto r = pipeline.run(cloud);
    std::printf(" %s n=%zu", r.label.c_str(), r.filtered_points);
    for (double m : r.margins) std::printf(" %a", m);
    if (r.has_grasp) {
      std::printf(" %s %a", r.grasp.strategy.c_str(), r.grasp.width);
      for (int i = 0; i < 3; ++i) std::printf(" %a", r.grasp.position[i]);
      for (int i = 0; i < 9; ++i) std::printf(" %a", r.grasp.frame.data()[i]);
    }
    pcl_grasp::ShapeSignatureEstimator est;
    for (float v : est.compute(*r.aligned_cloud)) std::printf(" %a", v);
  } catch (const std::exception& e) { std::printf(" error %s", e.what()); }
  std::printf("\n");
}
int main(int argc, char** argv) {
  pcl_grasp::Pipeline<pcl::PointXYZ> pipeline(pcl_grasp::loadPipelineConfig(argv[1]));
  for (const auto& kind : pcl_grasp::synthetic::objectKinds())
    for (std::size_t n : {2000, 10000, 30000})
      for (unsigned seed : {1u, 2u, 3u}) {
        pcl_grasp::MeshSampler sampler;
        sampler.setInputMesh(std::make_shared<pcl_grasp::TriangleMesh>(pcl_grasp::synthetic::makeObject(kind)));
        sampler.setParameters({n, seed});
        auto cloud = std::make_shared<Cloud>();
        sampler.sample(*cloud);
        Eigen::Affine3f t = Eigen::Affine3f::Identity();
        t.rotate(Eigen::AngleAxisf(0.7f * seed, Eigen::Vector3f::UnitZ()));
        t.translation() << 0.1f * seed, -0.05f, 0.f;
        auto moved = std::make_shared<Cloud>();
        pcl::transformPointCloud(*cloud, *moved, t);
        emit(kind + "/" + std::to_string(n) + "/" + std::to_string(seed), pipeline, moved);
      }
  for (int i = 2; i < argc; ++i) {
    try {
      auto cloud = pcl_grasp::io::loadObject<pcl::PointXYZ>(argv[i]);
      emit(argv[i], pipeline, cloud);
    } catch (const std::exception& e) { std::printf("%s load error %s\n", argv[i], e.what()); }
  }
}
