// pcl_grasp.Result: read-only views of a PipelineResult as Python values.
#include "python_result.h"

#include "bindings.h"
#include "python_values.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
py::dict
perClass(const std::vector<std::string>& classes, const std::vector<double>& values)
{
  py::dict out;
  for (std::size_t i = 0; i < classes.size() && i < values.size(); ++i)
    out[py::str(classes[i])] = values[i];
  return out;
}

/** The aligned cloud as a float32 (M, 3) array over the cloud's own memory (which the array keeps
 * alive): no copy. */
py::array
alignedPoints(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud)
{
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  const auto owner = new Cloud::ConstPtr(cloud ? cloud : std::make_shared<const Cloud>());
  const py::capsule keep_alive(owner, [](void* p) { delete static_cast<Cloud::ConstPtr*>(p); });
  const Cloud& points = **owner;
  py::array_t<float> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}},
                         {static_cast<py::ssize_t>(sizeof(pcl::PointXYZ)),
                          static_cast<py::ssize_t>(sizeof(float))},
                         points.empty() ? nullptr : points.front().data, keep_alive);
  // Read-only: the cloud is the result's (shared with Result.aligned_points of the same result).
  out.attr("setflags")(py::arg("write") = false);
  return std::move(out);
}

std::string
resultRepr(const PythonResult& r)
{
  std::string text = "Result(label='" + r.result.label + "', rejected=" +
                     (r.result.rejected ? "True" : "False");
  if (r.result.has_grasp) {
    const auto& p = r.result.grasp.position;
    char grasp[160];
    std::snprintf(grasp, sizeof(grasp), ", grasp='%s' at [%.4f, %.4f, %.4f]",
                  r.result.grasp.strategy.c_str(), p.x(), p.y(), p.z());
    text += grasp;
  }
  else
    text += ", grasp=None";
  text += ", points=" + std::to_string(r.result.input_points) + ", warnings=" +
          std::to_string(r.result.warnings.size()) + ")";
  return text;
}
}  // namespace

void
bindResult(py::module_& m)
{
  py::class_<PythonResult>(
      m, "Result",
      "What Pipeline.classify found for one object: the class, the margins, the grasp in the "
      "frame of the points given, the time of each stage. Read-only.\n\n"
      "to_dict() (and to_json()) give exactly the JSON line pcl_grasp_classify prints for a file, "
      "without its \"file\" key.")
      .def_property_readonly(
          "label", [](const PythonResult& r) { return r.result.label; },
          "One of classes, or 'unknown' if rejected.")
      .def_property_readonly(
          "rejected", [](const PythonResult& r) { return r.result.rejected; },
          "True if the best margin was below the rejection margin (label is then 'unknown').")
      .def_property_readonly(
          "classes", [](const PythonResult& r) { return r.result.classes; },
          "The classifier's classes, in its order.")
      .def_property_readonly(
          "margins",
          [](const PythonResult& r) { return perClass(r.result.classes, r.result.margins); },
          "The one-vs-rest decision value per class (dict, in the classifier's order).")
      .def_property_readonly(
          "probabilities",
          [](const PythonResult& r) {
            return perClass(r.result.classes, r.result.probabilities);
          },
          "Per class, when the model bundle was trained with probabilities; else empty.")
      .def_property_readonly(
          "grasp",
          [](const PythonResult& r) -> std::optional<pcl_grasp::Grasp> {
            if (!r.result.has_grasp)
              return std::nullopt;
            return r.result.grasp;
          },
          "The Grasp in the frame of the points given, or None if no strategy could plan one "
          "(warnings say why; the classification still holds).")
      .def_property_readonly(
          "has_grasp", [](const PythonResult& r) { return r.result.has_grasp; },
          "grasp is not None.")
      .def_property_readonly(
          "timings_ms",
          [](const PythonResult& r) {
            py::dict out;
            for (const auto& [stage, ms] : r.result.timings_ms)
              out[py::str(stage)] = ms;
            return out;
          },
          "Milliseconds per stage, in run order: each filter by its name, 'alignment', "
          "'signature', 'classifier', 'grasp' and 'total' (the C++ Pipeline::run's own clock).")
      .def_property_readonly(
          "warnings", [](const PythonResult& r) { return r.result.warnings; },
          "Dropped NaN rows, grasp fallbacks and other problems that did not stop the run, one "
          "sentence each.")
      .def_property_readonly(
          "sensor_origin",
          [](const PythonResult& r) -> py::object {
            if (!r.result.sensor_origin)
              return py::none();
            return toArray(*r.result.sensor_origin);
          },
          "The camera position the grasp strategies were given (float64 (3,)), or None when it "
          "was not known or not used (warnings say why).")
      .def_property_readonly(
          "sensor_origin_source",
          [](const PythonResult& r) {
            return std::string(pcl_grasp::toString(r.sensor_origin_source));
          },
          "'option' if classify was given a sensor_origin, else 'none'.")
      .def_property_readonly(
          "up", [](const PythonResult& r) { return toArray(r.result.up); },
          "The up direction the object was stood on, in the frame of the points given (unit, "
          "float64 (3,)).")
      .def_property_readonly(
          "input_points",
          [](const PythonResult& r) { return r.result.input_points; },
          "Rows with three finite coordinates (rows with a NaN or infinity are dropped first).")
      .def_property_readonly(
          "filtered_points",
          [](const PythonResult& r) { return r.result.filtered_points; },
          "Points left after the filter stages: what the signature and the grasp saw.")
      .def_property_readonly(
          "input_to_aligned",
          [](const PythonResult& r) { return toArray(r.result.input_to_aligned.matrix()); },
          "float64 (4, 4): maps the frame of the points given to the aligned frame the "
          "signature and grasp estimators work in (+Z up, base on z = 0).")
      .def_property_readonly(
          "aligned_points",
          [](const PythonResult& r) { return alignedPoints(r.result.aligned_cloud); },
          "The filtered points in the aligned frame, float32 (M, 3), read-only (a view of the "
          "result's cloud, not a copy).")
      .def(
          "to_json",
          [](const PythonResult& r) {
            return pcl_grasp::resultJson(r.result, {"", "", r.sensor_origin_source});
          },
          "The result as the one-line JSON object pcl_grasp_classify prints for a file (without "
          "\"file\").")
      .def(
          "to_dict",
          [](const PythonResult& r) {
            return py::module_::import("json").attr("loads")(
                pcl_grasp::resultJson(r.result, {"", "", r.sensor_origin_source}));
          },
          "to_json() parsed: the same keys and values as pcl_grasp_classify's JSON line "
          "(class, rejected, margins, [probabilities], grasp or None, sensor_origin, "
          "sensor_origin_source, up, timings_ms, warnings, points). Numbers are rounded as "
          "there (6 significant digits; timings 4); the attributes have them in full.")
      .def("__repr__", &resultRepr);
}

}  // namespace pcl_grasp_python
