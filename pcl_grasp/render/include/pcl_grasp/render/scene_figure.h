#pragma once

#include <pcl_grasp/grasping/gripper_model.h>
#include <pcl_grasp/pipeline/scene_result.h>
#include <pcl_grasp/render/camera.h>
#include <pcl_grasp/render/canvas.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** What a SceneFigure draws: the frame, what ScenePipeline found in it, the gripper. */
struct SceneFigureData
{
  std::string name;
  pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr cloud;
  /** The frame has colours (else it is drawn shaded by depth). */
  bool has_colour = true;
  SceneResult result;
  GripperModel gripper;
};

/** One PNG-ready image of a frame: on the left the frame as the camera saw it (the colour image
 * where the cloud has colour, else grey shaded by depth), the table's hull, each object outlined
 * in its own colour with its id and class, and each grasp's gripper (closed at the grasp, the
 * fingers filled, the approach arrow); on the right the table seen from above (along its normal,
 * the camera at the bottom) with the same colours; below, a caption line per object (class,
 * margin, grasp, warnings) and the frame's times.
 *
 * The camera view of an organized frame is pixel for pixel the frame (its pinhole is fitted to
 * the points: u = f x / z + (width - 1) / 2, the same for v); an unorganized frame is splatted
 * through a 60-degree camera at the sensor origin looking along +Z. Deterministic.
 *
 * \code
 * pcl_grasp::SceneFigure figure;
 * figure.render(data).savePng("scene.png");
 * \endcode */
class SceneFigure
{
public:
  using Ptr = std::shared_ptr<SceneFigure>;
  using ConstPtr = std::shared_ptr<const SceneFigure>;

  struct Parameters
  {
    int panel_width = 640;   ///< width of each of the two views, px, in [160, 4000]
    int panel_height = 480;  ///< their height, px, in [120, 4000]
    double text_scale = 0.45;
    bool show_timings = true;
    /** Caption lines at most (objects beyond are summed up in one line). */
    int max_caption_lines = 14;
  };

  SceneFigure();
  /** Throws ParameterError naming the field out of range. */
  explicit SceneFigure(const Parameters& parameters);

  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Throws InputError if data has no cloud. */
  Canvas
  render(const SceneFigureData& data) const;

  /** The camera of the left view (the frame's pinhole, fitted for an organized frame). */
  Camera
  frameCamera(const SceneFigureData& data) const;

  /** The colour of object id (the palette repeats after 8). */
  static Colour
  objectColour(int id);

  static const char*
  getClassName()
  {
    return "SceneFigure";
  }

private:
  Canvas
  renderFrameView(const SceneFigureData& data) const;
  Canvas
  renderTopView(const SceneFigureData& data) const;

  Parameters parameters_;
};

}  // namespace pcl_grasp
