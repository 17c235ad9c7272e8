#include <pcl_grasp/features/shape_signature_estimator.h>

#include <charconv>
#include <memory>
#include <sstream>

namespace pcl_grasp
{
namespace
{
using Parameters = ShapeSignatureEstimator::Estimation::Parameters;
using HandleMethod = ShapeSignatureEstimator::Estimation::HandleMethod;

// configuration() must list every field; a field added to a block's Parameters changes its size
// (on LP64) and stops the build here until it is written out below.
#define PCL_GRASP_CONFIGURATION_LISTS(field, bytes)                                               \
  static_assert(sizeof(void*) != 8 || sizeof(Parameters::field) == (bytes),                     \
                "a field of " #field " is missing from ShapeSignatureEstimator::configuration")
PCL_GRASP_CONFIGURATION_LISTS(axis_ratio, 24);
PCL_GRASP_CONFIGURATION_LISTS(taper, 16);
PCL_GRASP_CONFIGURATION_LISTS(circle, 40);
PCL_GRASP_CONFIGURATION_LISTS(rectangle, 40);
PCL_GRASP_CONFIGURATION_LISTS(cylinder_handle, 32);
PCL_GRASP_CONFIGURATION_LISTS(hough_handle, 112);
#undef PCL_GRASP_CONFIGURATION_LISTS

/** Writes " key=value" pairs; doubles in their shortest round-trip form. */
class ConfigurationWriter
{
public:
  explicit ConfigurationWriter(const std::string& head) { line_ << head; }

  void
  add(const std::string& key, double value)
  {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    line_ << ' ' << key << '=' << std::string(buffer, result.ptr);
  }

  void
  add(const std::string& key, long long value)
  {
    line_ << ' ' << key << '=' << value;
  }

  void
  add(const std::string& key, int value)
  {
    add(key, static_cast<long long>(value));
  }

  void
  add(const std::string& key, std::size_t value)
  {
    line_ << ' ' << key << '=' << value;
  }

  void
  add(const std::string& key, bool value)
  {
    line_ << ' ' << key << '=' << (value ? "true" : "false");
  }

  void
  add(const std::string& key, const char* value)
  {
    line_ << ' ' << key << '=' << value;
  }

  void
  addEnds(const std::string& prefix, const EndSliceParameters& ends)
  {
    add(prefix + "slice_fraction", ends.slice_fraction);
    add(prefix + "max_slice_fraction", ends.max_slice_fraction);
    add(prefix + "min_slice_points", ends.min_slice_points);
    add(prefix + "outline_sectors", ends.outline_sectors);
    add(prefix + "outline_tolerance", ends.outline_tolerance);
  }

  std::string
  str() const
  {
    return line_.str();
  }

private:
  std::ostringstream line_;
};
}  // namespace

ShapeSignatureEstimator::ShapeSignatureEstimator(const Estimation::Parameters& parameters)
{
  estimation_.setParameters(parameters);
}

std::string
ShapeSignatureEstimator::name() const
{
  return "ours";
}

std::vector<std::string>
ShapeSignatureEstimator::entryNames() const
{
  const auto& names = shapeSignatureEntryNames();
  return std::vector<std::string>(names.begin(), names.end());
}

std::string
ShapeSignatureEstimator::configuration() const
{
  const Parameters& p = estimation_.getParameters();
  ConfigurationWriter w(name());
  w.add("handle", p.handle == HandleMethod::hough ? "hough" : "cylinder");

  w.add("axis_ratio.use_principal_axes", p.axis_ratio.use_principal_axes);
  w.add("axis_ratio.extent_trim_fraction", p.axis_ratio.extent_trim_fraction);
  w.add("axis_ratio.refine_axes", p.axis_ratio.refine_axes);

  w.add("taper.initial_slice_fraction", p.taper.initial_slice_fraction);
  w.add("taper.min_points_per_slice", p.taper.min_points_per_slice);

  w.addEnds("circle.ends.", p.circle.ends);
  w.add("circle.c", p.circle.c);

  w.addEnds("rectangle.ends.", p.rectangle.ends);
  w.add("rectangle.c", p.rectangle.c);

  const auto& cylinder = p.cylinder_handle;
  w.add("cylinder_handle.rotation_steps", cylinder.rotation_steps);
  w.add("cylinder_handle.shell_width_fraction", cylinder.shell_width_fraction);
  w.add("cylinder_handle.c", cylinder.c);
  w.add("cylinder_handle.refit_iterations", cylinder.refit_iterations);
  w.add("cylinder_handle.fit_on_3d_hull", cylinder.fit_on_3d_hull);

  const auto& hough = p.hough_handle;
  w.add("hough_handle.raster_resolution", hough.raster_resolution);
  w.add("hough_handle.closing_spacing_factor", hough.closing_spacing_factor);
  w.add("hough_handle.hole_fill_fraction", hough.hole_fill_fraction);
  w.add("hough_handle.hough_rho_resolution_px", hough.hough_rho_resolution_px);
  w.add("hough_handle.hough_theta_resolution_rad", hough.hough_theta_resolution_rad);
  w.add("hough_handle.hough_threshold_fraction", hough.hough_threshold_fraction);
  w.add("hough_handle.hough_min_votes_fraction", hough.hough_min_votes_fraction);
  w.add("hough_handle.max_line_tilt_rad", hough.max_line_tilt_rad);
  w.add("hough_handle.line_cluster_fraction", hough.line_cluster_fraction);
  w.add("hough_handle.min_relative_votes", hough.min_relative_votes);
  w.add("hough_handle.max_outside_fraction", hough.max_outside_fraction);
  w.add("hough_handle.boundary_margin_fraction", hough.boundary_margin_fraction);
  w.add("hough_handle.asymmetry_ratio_threshold", hough.asymmetry_ratio_threshold);
  w.add("hough_handle.c", hough.c);
  return w.str();
}

std::vector<float>
ShapeSignatureEstimator::compute(const Cloud& cloud)
{
  // Non-owning: the cloud outlives this call, and nothing reads the input after it.
  estimation_.setInputCloud(Cloud::ConstPtr(&cloud, [](const Cloud*) {}));
  pcl::PointCloud<ShapeSignature14> output;
  estimation_.compute(output);
  return std::vector<float>(output[0].histogram,
                            output[0].histogram + ShapeSignature14::descriptorSize());
}

}  // namespace pcl_grasp
