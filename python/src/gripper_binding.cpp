// pcl_grasp.GripperModel: the parallel gripper grasps are planned for.
#include "bindings.h"

#include <pcl_grasp/grasping/gripper_model.h>

#include <cstdio>
#include <string>

namespace py = pybind11;

namespace pcl_grasp_python
{
void
bindGripperModel(py::module_& m)
{
  using pcl_grasp::GripperModel;
  const GripperModel d;
  py::class_<GripperModel>(
      m, "GripperModel",
      "The parallel gripper the grasps are planned for; all lengths in metres. The defaults are "
      "a common 2-finger adaptive gripper (e.g. Robotiq 2F-85, 85 mm stroke) and are what the "
      "shipped configuration uses.\n\n"
      ">>> pcl_grasp.Pipeline(gripper=pcl_grasp.GripperModel(max_opening=0.11, palm_width=0.14))")
      .def(py::init([](float max_opening, float finger_depth, float finger_width,
                       float palm_width, float palm_depth) {
             GripperModel g{max_opening, finger_depth, finger_width, palm_width, palm_depth};
             g.validate();
             return g;
           }),
           py::kw_only(), py::arg("max_opening") = d.max_opening,
           py::arg("finger_depth") = d.finger_depth, py::arg("finger_width") = d.finger_width,
           py::arg("palm_width") = d.palm_width, py::arg("palm_depth") = d.palm_depth,
           "Raises ParameterError (a ValueError) naming a field out of range.")
      .def_readwrite("max_opening", &GripperModel::max_opening,
                     "Widest distance between the finger pads, > 0.")
      .def_readwrite("finger_depth", &GripperModel::finger_depth,
                     "Finger length from palm to tip: how deep it can reach, > 0.")
      .def_readwrite("finger_width", &GripperModel::finger_width,
                     "Finger extent along the grasp axis, > 0.")
      .def_readwrite("palm_width", &GripperModel::palm_width,
                     "Palm extent along the closing direction, >= max_opening.")
      .def_readwrite("palm_depth", &GripperModel::palm_depth,
                     "Palm extent along the approach, > 0.")
      .def("validate", &GripperModel::validate,
           "Raises ParameterError (a ValueError) naming a field out of range.")
      .def("__eq__",
           [](const GripperModel& a, const GripperModel& b) {
             return a.max_opening == b.max_opening && a.finger_depth == b.finger_depth &&
                    a.finger_width == b.finger_width && a.palm_width == b.palm_width &&
                    a.palm_depth == b.palm_depth;
           },
           py::is_operator())
      .def("__repr__", [](const GripperModel& g) {
        char text[200];
        std::snprintf(text, sizeof(text),
                      "GripperModel(max_opening=%g, finger_depth=%g, finger_width=%g, "
                      "palm_width=%g, palm_depth=%g)",
                      g.max_opening, g.finger_depth, g.finger_width, g.palm_width, g.palm_depth);
        return std::string(text);
      });
}

}  // namespace pcl_grasp_python
