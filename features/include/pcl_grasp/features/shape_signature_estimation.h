#pragma once

#include <pcl_grasp/features/axis_ratio_estimation.h>
#include <pcl_grasp/features/cylinder_handle_estimation.h>
#include <pcl_grasp/features/global_shape_feature.h>
#include <pcl_grasp/features/hough_handle_estimation.h>
#include <pcl_grasp/features/projected_circle_fit.h>
#include <pcl_grasp/features/projected_rectangle_fit.h>
#include <pcl_grasp/features/shape_signature.h>
#include <pcl_grasp/features/taper_estimation.h>

#include <pcl/point_types.h>

#include <memory>

namespace pcl_grasp
{
/** The composite: the paper's 14-value shape signature (features 1-14, section II.A) in one
 * ShapeSignature14 point, entry names shapeSignatureEntryNames().
 *
 * compute() runs, on the same input cloud and indices, AxisRatioEstimation (entries 0-2),
 * TaperEstimation (3-8), ProjectedCircleFit (9-10), ProjectedRectangleFit (11-12) and the chosen
 * handle feature (13): CylinderHandleEstimation (the paper's rotation-based fit, the default) or
 * HoughHandleEstimation. Each entry is exactly the value that block gives when run alone with the
 * same parameters; see each block's header for its definition, its assumptions and its
 * degenerate cases. The input is expected in the frame UprightAlignment gives (Z up, base on
 * z = 0, centred on the Z axis, with normalize_yaw for the axis-aligned tapers).
 *
 * Errors: an InputError or ParameterError of a block propagates unchanged (its message names the
 * block). The blocks' documented defined values for degenerate input stay as they are, so the
 * output is always 14 finite values in [0, 1] or an exception.
 *
 * The sub-estimators stay accessible after compute() for their side results (the fitted
 * cylinder, the handle indices, the boundary lines, the end circles); the handle block not chosen
 * is not run and its getters keep their previous state.
 *
 * \code
 * pcl_grasp::ShapeSignatureEstimation<pcl::PointXYZ> signature;
 * signature.setInputCloud(aligned);
 * pcl::PointCloud<pcl_grasp::ShapeSignature14> output;
 * signature.compute(output);
 * const float handle = output[0].histogram[13];
 * const pcl::Indices& handle_points = signature.getCylinderHandle().getHandleIndices();
 * \endcode */
template <typename PointInT>
class ShapeSignatureEstimation : public GlobalShapeFeature<PointInT, ShapeSignature14>
{
public:
  using Ptr = std::shared_ptr<ShapeSignatureEstimation<PointInT>>;
  using ConstPtr = std::shared_ptr<const ShapeSignatureEstimation<PointInT>>;
  using PointCloudOut = typename GlobalShapeFeature<PointInT, ShapeSignature14>::PointCloudOut;

  /** Which feature gives entry 13. */
  enum class HandleMethod
  {
    cylinder,  ///< CylinderHandleEstimation
    hough      ///< HoughHandleEstimation
  };

  /** The blocks' own Parameters (their defaults and ranges are documented in their headers). */
  struct Parameters
  {
    typename AxisRatioEstimation<PointInT>::Parameters axis_ratio;
    typename TaperEstimation<PointInT>::Parameters taper;
    typename ProjectedCircleFit<PointInT>::Parameters circle;
    typename ProjectedRectangleFit<PointInT>::Parameters rectangle;
    typename CylinderHandleEstimation<PointInT>::Parameters cylinder_handle;
    typename HoughHandleEstimation<PointInT>::Parameters hough_handle;
    /** The cylinder fit by default: it also gives the mug grasp its cylinder and symmetry angle,
     * and needs no raster resolution tuned to the point density. */
    HandleMethod handle = HandleMethod::cylinder;
  };

  ShapeSignatureEstimation();

  /** Validates every block's parameters (ParameterError naming the block and the field; an
   * unknown handle method names "handle"); on error nothing changes. */
  void setParameters(const Parameters& parameters);
  const Parameters& getParameters() const { return parameters_; }

  /** The blocks, with their side results after compute(). */
  const AxisRatioEstimation<PointInT>& getAxisRatio() const { return axis_ratio_; }
  const TaperEstimation<PointInT>& getTaper() const { return taper_; }
  const ProjectedCircleFit<PointInT>& getCircleFit() const { return circle_; }
  const ProjectedRectangleFit<PointInT>& getRectangleFit() const { return rectangle_; }
  /** Valid after compute() with HandleMethod::cylinder. */
  const CylinderHandleEstimation<PointInT>& getCylinderHandle() const { return cylinder_handle_; }
  /** Valid after compute() with HandleMethod::hough. */
  const HoughHandleEstimation<PointInT>& getHoughHandle() const { return hough_handle_; }

protected:
  void computeFeature(PointCloudOut& output) override;

private:
  /** Runs one block on this feature's input and indices; copies its N values to output from
   * offset on. */
  template <typename Block, int N>
  void runBlock(Block& block, ShapeSignature14& output, int offset);
  /** Gives a block this feature's input and indices, as runBlock does. */
  template <typename Block>
  void attach(Block& block) const;

  // The finite points of the input and their indices, converted once for every block.
  std::vector<Eigen::Vector3d> points_;
  pcl::Indices point_indices_;

  Parameters parameters_;
  AxisRatioEstimation<PointInT> axis_ratio_;
  TaperEstimation<PointInT> taper_;
  ProjectedCircleFit<PointInT> circle_;
  ProjectedRectangleFit<PointInT> rectangle_;
  CylinderHandleEstimation<PointInT> cylinder_handle_;
  HoughHandleEstimation<PointInT> hough_handle_;
};

}  // namespace pcl_grasp
