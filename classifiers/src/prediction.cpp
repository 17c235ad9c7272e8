#include <pcl_grasp/classifiers/prediction.h>
#include <pcl_grasp/core/errors.h>

#include <cmath>

namespace pcl_grasp
{
Prediction
decideClass(const std::vector<double>& margins, const std::vector<std::string>& classes,
            double rejection_margin)
{
  if (margins.empty())
    throw InputError("decideClass: no margins");
  if (margins.size() != classes.size())
    throw InputError("decideClass: " + std::to_string(margins.size()) + " margins for " +
                     std::to_string(classes.size()) + " classes");
  if (std::isnan(rejection_margin) || rejection_margin == std::numeric_limits<double>::infinity())
    throw ParameterError("decideClass: rejection_margin must be finite or -inf");
  std::size_t best = 0;
  for (std::size_t i = 0; i < margins.size(); ++i) {
    if (std::isnan(margins[i]))
      throw InputError("decideClass: margin of class '" + classes[i] + "' is NaN");
    // One positive, the most positive of several, or the least negative: all the largest margin.
    if (margins[i] > margins[best])
      best = i;
  }
  Prediction prediction;
  prediction.margins = margins;
  prediction.rejected = margins[best] < rejection_margin;
  prediction.label = prediction.rejected ? kUnknownLabel : classes[best];
  return prediction;
}

}  // namespace pcl_grasp
