// pcl_grasp.SceneResult, SceneObject and Table: read-only views of a SceneResult as Python values.
#include "python_scene_result.h"

#include "bindings.h"
#include "python_result.h"
#include "python_values.h"

#include <pcl_grasp/pipeline/scene_result_json.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
using pcl_grasp::SceneObjectResult;
using pcl_grasp::TablePlane;

py::array_t<std::int64_t>
indexArray(const pcl::Indices& indices)
{
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(indices.size()));
  auto values = out.mutable_unchecked<1>();
  for (std::size_t i = 0; i < indices.size(); ++i)
    values(static_cast<py::ssize_t>(i)) = indices[i];
  return out;
}

py::dict
timingsDict(const std::vector<std::pair<std::string, double>>& timings)
{
  py::dict out;
  for (const auto& [stage, ms] : timings)
    out[py::str(stage)] = ms;
  return out;
}

std::string
sceneJson(const PythonSceneResult& r, bool indices)
{
  pcl_grasp::SceneJsonContext context;
  context.with_indices = indices;
  return pcl_grasp::sceneResultJson(r.result, context);
}

std::string
objectRepr(const SceneObjectResult& o)
{
  std::string text = "SceneObject(id=" + std::to_string(o.id) +
                     ", points=" + std::to_string(o.segment.indices.size()) + ", label=";
  text += o.classified ? "'" + o.result.label + "'" : std::string("None");
  if (o.has_grasp) {
    const auto& p = o.grasp.position;
    char grasp[160];
    std::snprintf(grasp, sizeof(grasp), ", grasp='%s' at [%.4f, %.4f, %.4f]",
                  o.grasp.strategy.c_str(), p.x(), p.y(), p.z());
    text += grasp;
  }
  else
    text += ", grasp=None";
  return text + ")";
}
}  // namespace

void
bindSceneResult(py::module_& m)
{
  py::class_<TablePlane>(m, "Table",
                         "The table ScenePipeline found in a frame, in the frame's coordinates. "
                         "Read-only.")
      .def_property_readonly(
          "found", [](const TablePlane& t) { return t.found; },
          "False when no plane qualified (problem says why; nothing else is meaningful then).")
      .def_property_readonly(
          "problem", [](const TablePlane& t) { return t.problem; },
          "Why no table was found ('' when found).")
      .def_property_readonly(
          "coefficients",
          [](const TablePlane& t) {
            py::array_t<double> out(4);
            auto v = out.mutable_unchecked<1>();
            for (py::ssize_t i = 0; i < 4; ++i)
              v(i) = t.coefficients[i];
            return out;
          },
          "float64 (4,): a, b, c, d with a x + b y + c z + d = 0, (a, b, c) the unit normal "
          "pointing up (a point's height above the table is n . p + d).")
      .def_property_readonly(
          "normal", [](const TablePlane& t) { return toArray(t.normal()); },
          "The unit normal, pointing up (float64 (3,)).")
      .def_property_readonly(
          "inliers", [](const TablePlane& t) { return indexArray(t.inliers); },
          "The table's points: int64 indices into the frame (row-major for an (H, W, 3) one).")
      .def_property_readonly(
          "hull",
          [](const TablePlane& t) {
            py::array_t<double> out({static_cast<py::ssize_t>(t.hull.size()), py::ssize_t{3}});
            auto v = out.mutable_unchecked<2>();
            for (std::size_t i = 0; i < t.hull.size(); ++i)
              for (py::ssize_t k = 0; k < 3; ++k)
                v(static_cast<py::ssize_t>(i), k) = t.hull[i][k];
            return out;
          },
          "float64 (K, 3): the convex hull of the inliers on the plane, in order around it.")
      .def("__repr__", [](const TablePlane& t) {
        return t.found ? "Table(found=True, inliers=" + std::to_string(t.inliers.size()) + ")"
                       : "Table(found=False, problem='" + t.problem + "')";
      });

  py::class_<SceneObjectResult>(
      m, "SceneObject",
      "One object of a frame: its points (indices into the frame), where it is, its class and "
      "its grasp in the frame's (camera) coordinates. Read-only.")
      .def_property_readonly(
          "id", [](const SceneObjectResult& o) { return o.id; },
          "Its number in the frame, from 0, largest object first.")
      .def_property_readonly(
          "indices", [](const SceneObjectResult& o) { return indexArray(o.segment.indices); },
          "Its points: int64 indices into the frame, ascending; for an (H, W, 3) frame "
          "row-major (numpy.unravel_index(indices, (H, W)) gives rows and columns).")
      .def_property_readonly(
          "points", [](const SceneObjectResult& o) { return o.segment.indices.size(); },
          "len(indices).")
      .def_property_readonly(
          "centroid", [](const SceneObjectResult& o) { return toArray(o.segment.centroid); },
          "The mean of its points (float64 (3,), the frame's coordinates).")
      .def_property_readonly(
          "height_m", [](const SceneObjectResult& o) { return o.segment.max_height_m; },
          "Its highest point above the table, m.")
      .def_property_readonly(
          "classified", [](const SceneObjectResult& o) { return o.classified; },
          "False when the object pipeline could not run on it (error says why).")
      .def_property_readonly(
          "error",
          [](const SceneObjectResult& o) -> std::optional<std::string> {
            if (o.classified)
              return std::nullopt;
            return o.error;
          },
          "Why it could not be classified, or None.")
      .def_property_readonly(
          "label",
          [](const SceneObjectResult& o) -> std::optional<std::string> {
            if (!o.classified)
              return std::nullopt;
            return o.result.label;
          },
          "One of the classes or 'unknown'; None when not classified.")
      .def_property_readonly(
          "rejected", [](const SceneObjectResult& o) { return o.classified && o.result.rejected; },
          "True if its best margin was below the rejection margin.")
      .def_property_readonly(
          "margins",
          [](const SceneObjectResult& o) {
            py::dict out;
            for (std::size_t i = 0; i < o.result.classes.size() && i < o.result.margins.size();
                 ++i)
              out[py::str(o.result.classes[i])] = o.result.margins[i];
            return out;
          },
          "The one-vs-rest decision value per class (dict; empty when not classified).")
      .def_property_readonly(
          "grasp",
          [](const SceneObjectResult& o) -> std::optional<pcl_grasp::Grasp> {
            if (!o.has_grasp)
              return std::nullopt;
            return o.grasp;
          },
          "The Grasp in the frame's (camera) coordinates, or None. One that meets the table or "
          "another object has feasible False (warnings say what it meets).")
      .def_property_readonly(
          "has_grasp", [](const SceneObjectResult& o) { return o.has_grasp; }, "grasp is not None.")
      .def_property_readonly(
          "warnings", [](const SceneObjectResult& o) { return o.result.warnings; },
          "The object pipeline's warnings and the scene check's, one sentence each.")
      .def_property_readonly(
          "result",
          [](const SceneObjectResult& o) {
            PythonResult out;
            out.result = o.result;
            out.sensor_origin_source = pcl_grasp::SensorOriginSource::option;
            return out;
          },
          "The object pipeline's Result, in the object's table frame (+Z the table's normal, +X "
          "away from the camera): timings, aligned points, the grasp there.")
      .def("__repr__", &objectRepr);

  py::class_<PythonSceneResult>(
      m, "SceneResult",
      "What Pipeline.classify_scene found in one frame: the table, the objects on it (largest "
      "first) and their grasps in the frame's coordinates. Read-only.\n\n"
      "to_dict() (and to_json()) give exactly the JSON line pcl_grasp_classify --scene prints "
      "for a frame, without its \"file\" key; indices=True adds each object's \"indices\" as "
      "--indices does.")
      .def_property_readonly(
          "objects", [](const PythonSceneResult& r) { return r.result.objects; },
          "A list of SceneObject, largest first; empty when there is no table or nothing on it "
          "(warnings say why).")
      .def_property_readonly(
          "table", [](const PythonSceneResult& r) { return r.result.table; }, "The Table.")
      .def_property_readonly(
          "warnings", [](const PythonSceneResult& r) { return r.result.warnings; },
          "Frame-level problems that did not stop the run: no table, no object, objects left "
          "out.")
      .def_property_readonly(
          "timings_ms", [](const PythonSceneResult& r) { return timingsDict(r.result.timings_ms); },
          "Milliseconds: 'table', 'objects', 'obstacles', 'classify' (every object's pipeline "
          "run), 'total'.")
      .def_property_readonly(
          "input_points", [](const PythonSceneResult& r) { return r.result.input_points; },
          "The frame's points, NaN ones included (H * W, or N).")
      .def_property_readonly(
          "finite_points", [](const PythonSceneResult& r) { return r.result.finite_points; },
          "The frame's points with three finite coordinates.")
      .def_property_readonly(
          "organized", [](const PythonSceneResult& r) { return r.result.organized; },
          "True for an (H, W, 3) frame with H > 1.")
      .def_property_readonly(
          "sensor_origin",
          [](const PythonSceneResult& r) { return toArray(r.result.sensor_origin); },
          "The camera position used (float64 (3,), the frame's coordinates).")
      .def("to_json", &sceneJson, py::kw_only(), py::arg("indices") = false,
           "The result as the one-line JSON object pcl_grasp_classify --scene prints for a frame "
           "(without \"file\"); indices=True: with each object's \"indices\" (--indices).")
      .def(
          "to_dict",
          [](const PythonSceneResult& r, bool indices) {
            return py::module_::import("json").attr("loads")(sceneJson(r, indices));
          },
          py::kw_only(), py::arg("indices") = false,
          "to_json() parsed: the keys and values of pcl_grasp_classify --scene's JSON line "
          "(table, objects, sensor_origin, organized, timings_ms, warnings, points). Numbers are "
          "rounded as there; the attributes have them in full.")
      .def("__repr__", [](const PythonSceneResult& r) {
        return "SceneResult(table=" + std::string(r.result.table.found ? "found" : "none") +
               ", objects=" + std::to_string(r.result.objects.size()) +
               ", points=" + std::to_string(r.result.input_points) +
               ", warnings=" + std::to_string(r.result.warnings.size()) + ")";
      });
}

}  // namespace pcl_grasp_python
