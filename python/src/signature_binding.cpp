// pcl_grasp.signature, signature_names, signature_entry_names.
#include "bindings.h"
#include "points_view.h"
#include "python_values.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/filters/upright_alignment.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

/** What pcl_grasp_features computes for a file: the object stood upright with its yaw
 * normalised (the frame the classifier is trained in), then the signature. */
py::array_t<float>
signature(const py::object& points, const std::string& name, const py::object& up,
          const py::object& sensor_origin)
{
  const PointsView view = viewPoints(points, "points");
  pcl_grasp::UprightAlignmentParameters alignment;
  alignment.normalize_yaw = true;
  if (!up.is_none())
    alignment.up = upDirection(up, "up");
  const auto origin = optionalVector3(sensor_origin, "sensor_origin");
  if (origin && !origin->allFinite())
    throw pcl_grasp::ParameterError("sensor_origin: not finite");
  const auto estimator = pcl_grasp::makeSignatureEstimator(name);

  std::vector<float> values;
  {
    const py::gil_scoped_release release;
    auto cloud = std::make_shared<Cloud>();
    copyFinitePoints(view, *cloud, "points");
    pcl_grasp::UprightAlignment<pcl::PointXYZ> align;
    align.setParameters(alignment);
    align.setInputCloud(cloud);
    Cloud aligned;
    align.filter(aligned);
    // VFH wants the camera in the aligned frame, as pcl_grasp_features gives it.
    aligned.sensor_origin_.setZero();
    if (origin)
      aligned.sensor_origin_.head<3>() = align.getTransform() * *origin;
    values = estimator->compute(aligned);
  }
  if (values.size() != estimator->size())
    throw pcl_grasp::InputError("signature " + estimator->name() + " gave " +
                                std::to_string(values.size()) + " values, " +
                                std::to_string(estimator->size()) + " expected");
  return py::array_t<float>(static_cast<py::ssize_t>(values.size()), values.data());
}
}  // namespace

void
bindSignature(py::module_& m)
{
  m.def("signature", &signature, py::arg("points"), py::arg("name") = "ours", py::kw_only(),
        py::arg("up") = py::none(), py::arg("sensor_origin") = py::none(),
        "The shape signature of one object as a float32 array (signature_entry_names(name) "
        "names its values): the points are stood upright (up: three numbers or an axis name; "
        "None: +Z) with their principal horizontal axis on +X, as the pipeline and "
        "pcl_grasp_features do, then the signature is computed.\n\n"
        "points: as Pipeline.classify takes them (rows with a NaN are dropped). name: 'ours', "
        "'esf', 'vfh', another registered signature or a concatenation such as 'ours+esf'. "
        "sensor_origin: the camera position in the points' frame (VFH uses it), or None.\n\n"
        "Raises InputError (a ValueError) for unusable points, ParameterError (a ValueError) "
        "for an unknown name.");
  m.def("signature_names", &pcl_grasp::signatureEstimatorNames,
        "The registered signature names, sorted ('esf', 'ours', 'vfh').");
  m.def(
      "signature_entry_names",
      [](const std::string& name) { return pcl_grasp::makeSignatureEstimator(name)->entryNames(); },
      py::arg("name") = "ours", "One name per value of signature(points, name).");
}

}  // namespace pcl_grasp_python
