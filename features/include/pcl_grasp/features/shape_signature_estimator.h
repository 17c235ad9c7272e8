#pragma once

#include <pcl_grasp/features/shape_signature_estimation.h>
#include <pcl_grasp/features/signature_estimator.h>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** Our 14-value shape signature (ShapeSignatureEstimation on pcl::PointXYZ) as a signature plugin,
 * registry name "ours". entryNames() are shapeSignatureEntryNames(); configuration() is "ours"
 * followed by every parameter as name=value (values in the shortest form that reads back to the
 * same double), so that two estimators with any differing parameter differ. */
class ShapeSignatureEstimator : public SignatureEstimator
{
public:
  using Estimation = ShapeSignatureEstimation<pcl::PointXYZ>;

  /** Throws ParameterError (naming the block and field) for invalid parameters. */
  explicit ShapeSignatureEstimator(const Estimation::Parameters& parameters = {});

  std::string
  name() const override;

  std::vector<std::string>
  entryNames() const override;

  std::string
  configuration() const override;

  std::vector<float>
  compute(const Cloud& cloud) override;

  /** The estimation, with the blocks' side results of the last compute() (the fitted cylinder,
   * the handle indices). */
  const Estimation&
  getEstimation() const
  {
    return estimation_;
  }

private:
  Estimation estimation_;
};

}  // namespace pcl_grasp
