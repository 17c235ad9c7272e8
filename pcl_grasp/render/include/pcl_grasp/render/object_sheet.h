#pragma once

#include <pcl_grasp/render/canvas.h>
#include <pcl_grasp/render/object_figure.h>
#include <pcl_grasp/render/object_figure_data.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_grasp
{
/** One tile of an ObjectSheet. */
struct SheetEntry
{
  /** The object (its name and predicted label are shown). */
  ObjectFigureData data;
  /** The true label, if known (empty: unknown). */
  std::string truth;
  /** If not empty the object could not be processed: the tile shows this instead. */
  std::string error;
};

/** Many objects in a grid of tiles, like the paper's Fig. 5 and 6: each tile one view of one
 * object (ObjectFigure::renderView) with its name and predicted class below. With a true label
 * the tile says "truth -> predicted" when they differ; a misclassified tile (isMisclassified) has a
 * palette::kMisclassified frame and its text in that colour. Tiles are filled row by row; the
 * image is exactly columns * tile_width by rows * tile_height.
 *
 * \code
 * pcl_grasp::ObjectSheet sheet;
 * sheet.render(entries).savePng("sheet.png");
 * \endcode */
class ObjectSheet
{
public:
  using Ptr = std::shared_ptr<ObjectSheet>;
  using ConstPtr = std::shared_ptr<const ObjectSheet>;

  struct Parameters
  {
    int columns = 0;          ///< tiles per row; 0: ceil(sqrt(entries)); in [0, 1000]
    int tile_width = 300;     ///< px, in [64, 4000]
    int tile_height = 300;    ///< px, in [64, 4000]
    FigureView view = FigureView::perspective;
    float point_radius_px = 1.5f;  ///< in [0, 50]
    bool show_gripper = true;
    /** The labels a truth must be one of to be marked when the prediction differs ("other"
     * objects are never marked). */
    std::vector<std::string> classes = {"bottle", "plate", "mug"};
    /** Frame thickness of a misclassified tile, px, in [1, 50]. */
    int frame_px = 4;
  };

  ObjectSheet();
  /** Throws ParameterError naming the field out of range. */
  explicit ObjectSheet(const Parameters& parameters);

  void
  setParameters(const Parameters& parameters);
  const Parameters&
  getParameters() const
  {
    return parameters_;
  }

  /** Columns and rows for that many entries (at least one tile). */
  std::pair<int, int>
  gridSize(std::size_t entries) const;

  /** Throws ParameterError for no entries or an image larger than Canvas::kMaxSize. */
  Canvas
  render(const std::vector<SheetEntry>& entries) const;

  /** truth is one of classes and predicted differs from it. */
  static bool
  isMisclassified(const std::string& truth, const std::string& predicted,
                  const std::vector<std::string>& classes);

  static const char*
  getClassName()
  {
    return "ObjectSheet";
  }

private:
  Canvas
  renderTile(const SheetEntry& entry) const;

  Parameters parameters_;
};

}  // namespace pcl_grasp
