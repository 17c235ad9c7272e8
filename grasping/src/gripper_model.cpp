#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/grasping/gripper_model.h>

#include <cmath>
#include <sstream>
#include <string>

namespace pcl_grasp
{
namespace
{
std::string
text(float value)
{
  std::ostringstream stream;
  stream << value;
  return stream.str();
}

void
requirePositive(const char* field, float value)
{
  if (!(std::isfinite(value) && value > 0.f))
    throw ParameterError(std::string("GripperModel: ") + field + " (" + text(value) +
                         ") must be finite and > 0");
}
}  // namespace

void
GripperModel::validate() const
{
  requirePositive("max_opening", max_opening);
  requirePositive("finger_depth", finger_depth);
  requirePositive("finger_width", finger_width);
  requirePositive("palm_width", palm_width);
  requirePositive("palm_depth", palm_depth);
  if (palm_width < max_opening)
    throw ParameterError("GripperModel: palm_width (" + text(palm_width) +
                         ") must be >= max_opening (" + text(max_opening) + ")");
}

}  // namespace pcl_grasp
