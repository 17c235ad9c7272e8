#pragma once

#include <pcl_grasp/render/camera.h>
#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/object_figure_data.h>

#include <memory>
#include <string>

namespace pcl_grasp
{
/** The canonical views of an object in the aligned frame (+Z up). */
enum class FigureView
{
  front,       ///< orthographic, looking along +Y: image right +X, up +Z
  side,        ///< orthographic, looking along -X: image right +Y, up +Z
  top,         ///< orthographic, looking down along -Z: image right +X, up +Y
  perspective  ///< from the front-right, 25 degrees above (azimuth 35 degrees from -Y towards +X)
};

/** "front", "side", "top", "perspective". */
std::string
toString(FigureView view);
/** The inverse of toString; ParameterError naming the valid names otherwise. */
FigureView
parseFigureView(const std::string& name);

/** One PNG-ready image of an object: the front, side and top views (orthographic, one common
 * scale, with a scale bar) and a perspective view in a 2 x 2 grid, above a caption with the
 * name, class, margins, rejection, grasp (strategy, width, score, feasible), stage times, warnings,
 * the annotations' caption lines and a colour legend.
 *
 * In every view: the points as splats shaded by depth (nearer = brighter), grey, the handle
 * points in palette::kHandle, the bucket maxima as large kBucketMaximum markers, the fitted
 * cylinder as a kCylinder outline (bottom and top circles and its two silhouette lines), the
 * grasp as a parallel gripper (GripperShape: two solid kGripper fingers at the grasp's width, the
 * palm's outline, and a kApproach arrow ending at the gripping point, marked with a cross), and
 * the annotation markers on top. Deterministic: the same data and parameters give the same
 * pixels.
 *
 * \code
 * pcl_grasp::ObjectFigure figure;
 * figure.render(data).savePng("figure.png");
 * \endcode */
class ObjectFigure
{
public:
  using Ptr = std::shared_ptr<ObjectFigure>;
  using ConstPtr = std::shared_ptr<const ObjectFigure>;

  struct Parameters
  {
    int width = 1200;                ///< image width, px, in [200, Canvas::kMaxSize]
    int height = 900;                ///< image height, px, in [200, Canvas::kMaxSize]
    float point_radius_px = 2.f;     ///< splat radius of a point, in [0, 50]
    float marker_radius_px = 6.f;    ///< bucket maxima, in [1, 50]
    float far_brightness = 0.35f;    ///< brightness of the farthest point, in [0, 1]
    float fill = 0.88f;              ///< share of a view the scene spans, in (0, 1]
    double text_scale = 0.0;         ///< Hershey font scale; 0: width / 2400 (0.5 at 1200 px)
    bool show_timings = true;        ///< the stage times line of the caption
    bool show_gripper = true;
  };

  ObjectFigure();
  /** Throws ParameterError naming the field out of range. */
  explicit ObjectFigure(const Parameters& parameters);

  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** The whole figure, width x height. Throws InputError if data has no cloud or no finite
   * point. */
  Canvas
  render(const ObjectFigureData& data) const;

  /** One view alone, width x height, without caption or title, the scene fitted to it. */
  Canvas
  renderView(const ObjectFigureData& data, FigureView view, int width, int height) const;

  /** The camera renderView uses (to find where something is drawn). metres_per_pixel > 0 fixes an
   * orthographic view's scale; 0 fits the scene. */
  Camera
  makeCamera(const ObjectFigureData& data, FigureView view, int width, int height,
             float metres_per_pixel = 0.f) const;

  static const char*
  getClassName()
  {
    return "ObjectFigure";
  }

private:
  void
  drawScene(const ObjectFigureData& data, const Camera& camera, Canvas& canvas) const;
  double
  textScale() const;

  Parameters parameters_;
};

}  // namespace pcl_grasp
