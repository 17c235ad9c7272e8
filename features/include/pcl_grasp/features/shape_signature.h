#pragma once

#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <array>
#include <ostream>

namespace pcl_grasp
{
/** The 14-value shape signature of ShapeSignatureEstimation, as a PCL point type (like
 * pcl::ESFSignature640), so that pcl::PointCloud<ShapeSignature14> works with pcl::io::savePCDFile,
 * pcl::io::loadPCDFile, pcl::copyPointCloud and the other templated PCL code. The PCD field is
 * "shape_signature" (14 floats). Entry i is named by shapeSignatureEntryNames()[i]; every value is
 * in [0, 1]. */
struct ShapeSignature14
{
  float histogram[14] = {0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};

  static constexpr int
  descriptorSize()
  {
    return 14;
  }

  /** "(v0, v1, ..., v13)". */
  friend std::ostream&
  operator<<(std::ostream& os, const ShapeSignature14& p);

  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

/** The names of the signature's entries, in order:
 * 0-2   axis_ratio_minor_major, axis_ratio_middle_major, axis_ratio_minor_middle
 *       (AxisRatioEstimation histogram[0..2]);
 * 3-5   taper_x, taper_y, taper_z (TaperEstimation histogram[0..2]);
 * 6-8   end_fraction_x, end_fraction_y, end_fraction_z (TaperEstimation histogram[3..5]);
 * 9-10  circle_fit_lower, circle_fit_upper (ProjectedCircleFit histogram[0..1]);
 * 11-12 rectangle_fit_lower, rectangle_fit_upper (ProjectedRectangleFit histogram[0..1]);
 * 13    handle (CylinderHandleEstimation or HoughHandleEstimation histogram[0]). */
const std::array<const char*, 14>&
shapeSignatureEntryNames();

}  // namespace pcl_grasp

POINT_CLOUD_REGISTER_POINT_STRUCT(pcl_grasp::ShapeSignature14,
                                  (float[14], histogram, shape_signature))
