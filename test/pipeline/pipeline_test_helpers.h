#pragma once
// Shared by the pipeline tests: generated objects, a small classifier trained on their "ours"
// signatures, and a bundle folder with a pipeline.yaml next to it.

#include "cloud_fixtures.h"
#include "test_support.h"

#include <pcl_grasp/classifiers/feature_table.h>
#include <pcl_grasp/classifiers/model_bundle.h>
#include <pcl_grasp/classifiers/one_vs_rest_svm.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/filter_stages.h>
#include <pcl_grasp/filters/mesh_sampler.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <pcl/point_types.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp_test
{
/** The pipeline tests' default: 2000 points (sample() from cloud_fixtures.h). */
inline XYZCloud::Ptr
sampleMesh(const pcl_grasp::TriangleMesh& mesh, std::size_t n = 2000, std::uint32_t seed = 1)
{
  return sample(mesh, n, seed);
}

inline pcl_grasp::TriangleMesh
mugMesh(float radius = 0.04f)
{
  pcl_grasp::synthetic::MugParameters p;
  p.radius = radius;
  p.segments = 48;
  return pcl_grasp::synthetic::makeMug(p);
}

inline pcl_grasp::TriangleMesh
bottleMesh(float radius = 0.035f)
{
  pcl_grasp::synthetic::BottleParameters p;
  p.body_radius = radius;
  p.segments = 48;
  return pcl_grasp::synthetic::makeBottle(p);
}

/** The default bowl scaled by scale. */
inline pcl_grasp::TriangleMesh
bowlMesh(float scale = 1.f)
{
  pcl_grasp::synthetic::BowlParameters p;
  p.top_radius *= scale;
  p.base_radius *= scale;
  p.height *= scale;
  p.segments = 48;
  return pcl_grasp::synthetic::makeBowl(p);
}

/** A one-vs-rest SVM on the "ours" signatures of three sizes each of mugs, bottles and bowls
 * (classes bottle, plate, mug), raw and voxelised, trained once per test binary. */
inline std::shared_ptr<const pcl_grasp::OneVsRestSvm>
smallClassifier()
{
  static const std::shared_ptr<const pcl_grasp::OneVsRestSvm> trained = [] {
    auto signature = pcl_grasp::makeSignatureEstimator("ours");
    std::vector<std::vector<float>> rows;
    std::vector<std::string> labels;
    const float scales[] = {0.9f, 1.f, 1.1f};
    std::uint32_t seed = 1;
    for (const float s : scales) {
      const std::pair<pcl_grasp::TriangleMesh, std::string> objects[] = {
          {mugMesh(0.04f * s), "mug"}, {bottleMesh(0.035f * s), "bottle"},
          {bowlMesh(s), "plate"}};
      for (const auto& object : objects) {
        // Raw and through the standard configuration's voxel grid, so that both kinds of
        // pipeline in the tests see clouds like the training ones.
        const auto raw = sampleMesh(object.first, 1500, seed++);
        auto voxelised = std::make_shared<XYZCloud>();
        pcl_grasp::makeVoxelGridStage<pcl::PointXYZ>({0.003f, 1})
            ->apply(sampleMesh(object.first, 3000, seed++), *voxelised);
        for (const auto& cloud : {raw, voxelised}) {
          rows.push_back(signature->compute(pcl_grasp::alignForSignature(*cloud)));
          labels.push_back(object.second);
        }
      }
    }
    auto svm = std::make_shared<pcl_grasp::OneVsRestSvm>();
    svm->train(rows, labels, {"bottle", "plate", "mug"});
    return std::shared_ptr<const pcl_grasp::OneVsRestSvm>(svm);
  }();
  return trained;
}

/** Saves smallClassifier() as a bundle of the "ours" signature (or of the given configuration)
 * into folder. */
inline void
saveSmallBundle(const std::string& folder, const std::string& configuration = "")
{
  const auto signature = pcl_grasp::makeSignatureEstimator("ours");
  pcl_grasp::saveBundle(folder, *smallClassifier(),
                        configuration.empty() ? signature->configuration() : configuration,
                        signature->size());
}

/** A configuration with a voxel grid and an outlier removal, the "ours" signature and the model
 * in the folder "model" next to it. */
inline std::string
standardConfigText()
{
  return "filters:\n"
         "  - type: voxel_grid\n"
         "    leaf_size_m: 0.003\n"
         "  - type: outlier_removal\n"
         "    mean_k: 10\n"
         "    stddev_multiplier: 2.5\n"
         "alignment:\n"
         "  up: [0, 0, 1]\n"
         "  normalize_yaw: true\n"
         "signature: ours\n"
         "model: model\n";
}

}  // namespace pcl_grasp_test
