#include "render_test_helpers.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/object_sheet.h>

#include <gtest/gtest.h>

using pcl_grasp::ObjectSheet;
using pcl_grasp::SheetEntry;

namespace
{
SheetEntry
entry(const std::string& predicted, const std::string& truth)
{
  SheetEntry e;
  e.data = pcl_grasp_test::mugFigureData();
  e.data.name = truth + " object";
  e.data.label = predicted;
  e.truth = truth;
  return e;
}

ObjectSheet::Parameters
smallTiles(int columns)
{
  ObjectSheet::Parameters parameters;
  parameters.columns = columns;
  parameters.tile_width = 120;
  parameters.tile_height = 100;
  return parameters;
}
}  // namespace

TEST(ObjectSheet, ImageIsColumnsTimesTheTileSize)
{
  const std::vector<SheetEntry> entries(5, entry("mug", "mug"));
  const auto sheet = ObjectSheet(smallTiles(2)).render(entries);
  EXPECT_EQ(sheet.getWidth(), 2 * 120);
  EXPECT_EQ(sheet.getHeight(), 3 * 100);
  // Automatic columns: ceil(sqrt(5)) = 3, two rows.
  EXPECT_EQ(ObjectSheet(smallTiles(0)).gridSize(5), std::make_pair(3, 2));
  EXPECT_EQ(ObjectSheet(smallTiles(0)).gridSize(1), std::make_pair(1, 1));
  EXPECT_EQ(ObjectSheet(smallTiles(10)).gridSize(3), std::make_pair(3, 1));
}

TEST(ObjectSheet, MisclassifiedTileHasARedFrame)
{
  const std::vector<SheetEntry> entries = {entry("mug", "mug"), entry("mug", "bottle"),
                                           entry("bottle", "other"), entry("unknown", "plate")};
  const auto sheet = ObjectSheet(smallTiles(4)).render(entries);
  const auto red = pcl_grasp::palette::kMisclassified;
  // Tiles 1 (bottle -> mug) and 3 (plate -> unknown) are framed, on every side.
  for (const int tile : {1, 3}) {
    const int x = tile * 120;
    EXPECT_EQ(sheet.getPixel(x + 1, 50), red) << tile;
    EXPECT_EQ(sheet.getPixel(x + 118, 50), red) << tile;
    EXPECT_EQ(sheet.getPixel(x + 60, 1), red) << tile;
    EXPECT_EQ(sheet.getPixel(x + 60, 98), red) << tile;
  }
  // The right one and the "other" one are not.
  for (const int tile : {0, 2}) {
    const int x = tile * 120;
    EXPECT_NE(sheet.getPixel(x + 1, 50), red) << tile;
    EXPECT_NE(sheet.getPixel(x + 60, 1), red) << tile;
  }
}

TEST(ObjectSheet, IsMisclassifiedOnlyForTheKnownClasses)
{
  const std::vector<std::string> classes = {"bottle", "plate", "mug"};
  EXPECT_TRUE(ObjectSheet::isMisclassified("bottle", "mug", classes));
  EXPECT_TRUE(ObjectSheet::isMisclassified("mug", "unknown", classes));
  EXPECT_FALSE(ObjectSheet::isMisclassified("mug", "mug", classes));
  EXPECT_FALSE(ObjectSheet::isMisclassified("other", "bottle", classes));
  EXPECT_FALSE(ObjectSheet::isMisclassified("", "bottle", classes));
}

TEST(ObjectSheet, ErrorTileIsDrawnInsteadOfTheObject)
{
  SheetEntry broken;
  broken.data.name = "broken.ply";
  broken.error = "cannot read";
  const auto sheet = ObjectSheet(smallTiles(2)).render({entry("mug", "mug"), broken});
  EXPECT_EQ(sheet.getWidth(), 240);
  // No points in the error tile: its view area is all background.
  EXPECT_EQ(sheet.getPixel(120 + 60, 30), pcl_grasp::palette::kBackground);
}

TEST(ObjectSheet, RejectsNoEntriesAndHugeSheets)
{
  EXPECT_THROW(ObjectSheet().render({}), pcl_grasp::ParameterError);
  ObjectSheet::Parameters parameters;
  parameters.tile_width = 4000;
  parameters.columns = 6;
  const std::vector<SheetEntry> entries(6, SheetEntry{});
  EXPECT_THROW(ObjectSheet(parameters).render(entries), pcl_grasp::ParameterError);
  parameters.tile_width = 10;
  EXPECT_THROW(ObjectSheet{parameters}, pcl_grasp::ParameterError);
}
