#include <pcl_grasp/features/shape_signature.h>

namespace pcl_grasp
{
std::ostream&
operator<<(std::ostream& os, const ShapeSignature14& p)
{
  os << '(';
  for (int i = 0; i < ShapeSignature14::descriptorSize(); ++i)
    os << (i == 0 ? "" : ", ") << p.histogram[i];
  return os << ')';
}

const std::array<const char*, 14>&
shapeSignatureEntryNames()
{
  static const std::array<const char*, 14> names = {
      "axis_ratio_minor_major", "axis_ratio_middle_major", "axis_ratio_minor_middle",
      "taper_x",                "taper_y",                 "taper_z",
      "end_fraction_x",         "end_fraction_y",          "end_fraction_z",
      "circle_fit_lower",       "circle_fit_upper",        "rectangle_fit_lower",
      "rectangle_fit_upper",    "handle"};
  return names;
}

}  // namespace pcl_grasp
