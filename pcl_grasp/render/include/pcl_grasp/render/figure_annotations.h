#pragma once

#include <pcl_grasp/render/colour.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_grasp
{
/** An extra point an ObjectFigure draws in every view, on top of everything, e.g. a grasp
 * contact found by GraspQuality. Positions and directions are in the figure's (aligned) frame. */
struct FigureMarker
{
  Eigen::Vector3f position = Eigen::Vector3f::Zero();
  Colour colour = palette::kContact;
  float radius_px = 5.f;
  /** Drawn next to the marker (empty: none). */
  std::string label;
  /** If not zero, an arrow from position to position + direction (m), e.g. a surface normal. */
  Eigen::Vector3f direction = Eigen::Vector3f::Zero();
};

/** An extra line of an ObjectFigure's caption. */
struct CaptionLine
{
  std::string text;
  Colour colour = palette::kText;
};

/** What a caller adds to an object figure beyond the pipeline's own results. */
struct FigureAnnotations
{
  std::vector<FigureMarker> markers;
  std::vector<CaptionLine> caption_lines;
  /** The legend's entry for the markers (in the first marker's colour). */
  std::string legend = "markers";
};

}  // namespace pcl_grasp
