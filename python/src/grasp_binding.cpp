// pcl_grasp.Grasp: a planned grasp, read-only, float64 arrays in the frame of the points given.
#include "bindings.h"
#include "python_values.h"

#include <pcl_grasp/grasping/grasp.h>

#include <pybind11/stl.h>

#include <cstdio>
#include <string>

namespace py = pybind11;

namespace pcl_grasp_python
{
namespace
{
std::string
graspRepr(const pcl_grasp::Grasp& g)
{
  char text[256];
  std::snprintf(text, sizeof(text),
                "Grasp(strategy='%s', position=[%.4f, %.4f, %.4f], approach=[%.3f, %.3f, %.3f], "
                "width=%.4f, score=%.3f, feasible=%s)",
                g.strategy.c_str(), g.position.x(), g.position.y(), g.position.z(),
                g.approach().x(), g.approach().y(), g.approach().z(), g.width, g.score,
                g.feasible ? "True" : "False");
  return text;
}
}  // namespace

void
bindGrasp(py::module_& m)
{
  using pcl_grasp::Grasp;
  py::class_<Grasp>(m, "Grasp",
                    "A parallel-gripper grasp, in the frame of the points given to classify() "
                    "(metres).\n\n"
                    "position is the gripping point between the finger pads; approach the "
                    "direction the gripper moves in to reach it (palm towards object); closing "
                    "the direction the fingers close along; axis = approach x closing. "
                    "Returned by Result.grasp; not constructed from Python.")
      .def_property_readonly(
          "position", [](const Grasp& g) { return toArray(g.position); },
          "The gripping point, float64 (3,), metres.")
      .def_property_readonly(
          "approach", [](const Grasp& g) { return toArray(Eigen::Vector3f(g.approach())); },
          "Unit approach direction (palm towards object), float64 (3,).")
      .def_property_readonly(
          "closing", [](const Grasp& g) { return toArray(Eigen::Vector3f(g.closing())); },
          "Unit direction the fingers close along (either sign), float64 (3,).")
      .def_property_readonly(
          "axis", [](const Grasp& g) { return toArray(Eigen::Vector3f(g.axis())); },
          "approach x closing, float64 (3,).")
      .def_property_readonly(
          "frame", [](const Grasp& g) { return toArray(g.frame); },
          "Rotation, float64 (3, 3): its columns are approach, closing and axis.")
      .def_property_readonly(
          "pose",
          [](const Grasp& g) {
            Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
            pose.topLeftCorner<3, 3>() = g.frame;
            pose.topRightCorner<3, 1>() = g.position;
            return toArray(pose);
          },
          "The gripper pose as a float64 (4, 4) homogeneous matrix: frame and position.")
      .def_property_readonly(
          "width", [](const Grasp& g) { return static_cast<double>(g.width); },
          "Opening needed to close on the object at position, metres.")
      .def_property_readonly(
          "score", [](const Grasp& g) { return static_cast<double>(g.score); },
          "Strategy-specific confidence in [0, 1].")
      .def_readonly("strategy", &Grasp::strategy,
                    "The estimator that planned it: bottle_side, plate_rim, mug_handle, "
                    "hough_handle, ...")
      .def_readonly("object_class", &Grasp::object_class, "The class it was planned for.")
      .def_readonly("feasible", &Grasp::feasible,
                    "False when the strategy knows the grasp cannot work (e.g. wider than the "
                    "gripper opens) and no fallback did better; warnings say why.")
      .def_readonly("warnings", &Grasp::warnings,
                    "The strategies' fallbacks and problems, one sentence each (also in "
                    "Result.warnings).")
      .def("__repr__", &graspRepr);
}

}  // namespace pcl_grasp_python
