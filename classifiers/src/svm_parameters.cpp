#include <pcl_grasp/classifiers/svm_parameters.h>
#include <pcl_grasp/core/errors.h>

#include "text_format.h"

#include <cmath>
#include <set>

namespace pcl_grasp
{
namespace
{
std::string
fieldError(const std::string& field, const std::string& problem)
{
  return "SvmParameters." + field + ": " + problem;
}
}  // namespace

const char*
kernelName(SvmParameters::Kernel kernel)
{
  switch (kernel) {
  case SvmParameters::Kernel::linear:
    return "linear";
  case SvmParameters::Kernel::quadratic:
    return "quadratic";
  case SvmParameters::Kernel::rbf:
    return "rbf";
  }
  return "invalid";
}

SvmParameters::Kernel
kernelFromName(const std::string& name)
{
  if (name == "linear")
    return SvmParameters::Kernel::linear;
  if (name == "quadratic")
    return SvmParameters::Kernel::quadratic;
  if (name == "rbf")
    return SvmParameters::Kernel::rbf;
  throw ParameterError(fieldError("kernel", "unknown kernel '" + name +
                                                "' (valid: linear, quadratic, rbf)"));
}

void
SvmParameters::validate() const
{
  if (kernel != Kernel::linear && kernel != Kernel::quadratic && kernel != Kernel::rbf)
    throw ParameterError(fieldError("kernel", "not one of linear, quadratic, rbf"));
  if (!std::isfinite(C) || C <= 0.0)
    throw ParameterError(fieldError("C", detail::formatDouble(C) + " is not finite and > 0"));
  if (!std::isfinite(gamma) || gamma < 0.0)
    throw ParameterError(
        fieldError("gamma", detail::formatDouble(gamma) + " is not finite and >= 0"));
  if (degree < 1 || degree > 10)
    throw ParameterError(fieldError("degree", std::to_string(degree) + " is not in [1, 10]"));
  if (!std::isfinite(coef0))
    throw ParameterError(fieldError("coef0", detail::formatDouble(coef0) + " is not finite"));
  if (std::isnan(rejection_margin) || rejection_margin == std::numeric_limits<double>::infinity())
    throw ParameterError(fieldError("rejection_margin", detail::formatDouble(rejection_margin) +
                                                            " is not finite or -inf"));
}

std::string
SvmParameters::toString() const
{
  auto boolean = [](bool value) { return value ? "true" : "false"; };
  return std::string("kernel=") + kernelName(kernel) + " C=" + detail::formatDouble(C) +
         " gamma=" + detail::formatDouble(gamma) + " degree=" + std::to_string(degree) +
         " coef0=" + detail::formatDouble(coef0) + " probability=" + boolean(probability) +
         " class_weights=" + boolean(class_weights) +
         " rejection_margin=" + detail::formatDouble(rejection_margin) +
         " seed=" + std::to_string(seed);
}

SvmParameters
SvmParameters::fromString(const std::string& text)
{
  SvmParameters parameters;
  std::set<std::string> seen;
  for (const auto& token : detail::splitWhitespace(text)) {
    const auto equals = token.find('=');
    if (equals == std::string::npos || equals == 0)
      throw ParameterError("SvmParameters: '" + token + "' is not field=value");
    const std::string field = token.substr(0, equals);
    const std::string value = token.substr(equals + 1);
    if (!seen.insert(field).second)
      throw ParameterError(fieldError(field, "given twice"));
    auto real = [&]() {
      double result = 0.0;
      if (!detail::parseDouble(value, result))
        throw ParameterError(fieldError(field, "'" + value + "' is not a number"));
      return result;
    };
    auto boolean = [&]() {
      if (value == "true")
        return true;
      if (value == "false")
        return false;
      throw ParameterError(fieldError(field, "'" + value + "' is not true or false"));
    };
    if (field == "kernel")
      parameters.kernel = kernelFromName(value);
    else if (field == "C")
      parameters.C = real();
    else if (field == "gamma")
      parameters.gamma = real();
    else if (field == "degree") {
      if (!detail::parseInt(value, parameters.degree))
        throw ParameterError(fieldError(field, "'" + value + "' is not an integer"));
    }
    else if (field == "coef0")
      parameters.coef0 = real();
    else if (field == "probability")
      parameters.probability = boolean();
    else if (field == "class_weights")
      parameters.class_weights = boolean();
    else if (field == "rejection_margin")
      parameters.rejection_margin = real();
    else if (field == "seed") {
      long long seed = 0;
      if (!detail::parseLongLong(value, seed) || seed < 0 ||
          seed > static_cast<long long>(std::numeric_limits<unsigned>::max()))
        throw ParameterError(fieldError(field, "'" + value + "' is not an unsigned integer"));
      parameters.seed = static_cast<unsigned>(seed);
    }
    else
      throw ParameterError(fieldError(field, "unknown field (valid: kernel, C, gamma, degree, "
                                             "coef0, probability, class_weights, "
                                             "rejection_margin, seed)"));
  }
  parameters.validate();
  return parameters;
}

}  // namespace pcl_grasp
