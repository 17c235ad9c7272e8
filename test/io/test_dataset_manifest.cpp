#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/io/dataset_manifest.h>

#include <gtest/gtest.h>

#include "test_support.h"

using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
const std::string kHeader = "path\tlabel\tambiguous\tquality\tup\tR\tscale_to_m\tmetric\theight_m\t"
                            "width_m\tdup_group\tsource\tlicense\tnote\n";

std::string
expectInputError(const std::string& path)
{
  try {
    pcl_grasp::readManifest(path);
  }
  catch (const pcl_grasp::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for " << path;
  return {};
}
}  // namespace

TEST(DatasetManifest, ReadsRowsWithPathsRelativeToTheManifest)
{
  TempDir dir;
  writeFile(dir.file("manifest.tsv"),
            kHeader +
                "objects/a.ply\tmug\t0\tok\t+Y\t1,0,0,0,0,-1,0,1,0\t0.001\t1\t0.1\t0.12\tg1\tweb\tMIT\t\n"
                "objects/b.obj\tplate\t1\tbroken\tR\t1,0,0,0,1,0,0,0,1\t1\t0\t\t\t\tweb\t?\tfragment\n");
  const auto rows = pcl_grasp::readManifest(dir.file("manifest.tsv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].path, (dir.path() / "objects/a.ply").string());
  EXPECT_EQ(rows[0].label, "mug");
  EXPECT_DOUBLE_EQ(rows[0].scale_to_m, 0.001);
  EXPECT_FLOAT_EQ(rows[0].rotation(1, 2), -1.f);
  EXPECT_FLOAT_EQ(rows[0].rotation(2, 1), 1.f);
  EXPECT_TRUE(rows[0].metric);
  EXPECT_TRUE(rows[0].isScorable());
  EXPECT_EQ(rows[0].dup_group, "g1");
  EXPECT_TRUE(rows[1].ambiguous);
  EXPECT_TRUE(rows[1].isBroken());
  EXPECT_FALSE(rows[1].isScorable());
  EXPECT_EQ(rows[1].note, "fragment");
}

TEST(DatasetManifest, MissingFileIsAnError)
{
  EXPECT_NE(expectInputError("/nonexistent/manifest.tsv").find("/nonexistent/manifest.tsv"),
            std::string::npos);
}

TEST(DatasetManifest, MissingRequiredColumnIsNamed)
{
  TempDir dir;
  writeFile(dir.file("m.tsv"), "path\tlabel\tscale_to_m\nx.ply\tmug\t1\n");
  EXPECT_NE(expectInputError(dir.file("m.tsv")).find("'R'"), std::string::npos);
}

TEST(DatasetManifest, MalformedRotationNamesLineAndColumn)
{
  TempDir dir;
  writeFile(dir.file("m.tsv"), kHeader + "a.ply\tmug\t0\tok\t+Z\t1,0,0,0,1,0\t1\t1\t\t\t\t\t\t\n");
  const std::string message = expectInputError(dir.file("m.tsv"));
  EXPECT_NE(message.find("m.tsv:2"), std::string::npos) << message;
  EXPECT_NE(message.find("column R"), std::string::npos) << message;
}

TEST(DatasetManifest, NonRotationMatrixIsRejected)
{
  TempDir dir;
  writeFile(dir.file("m.tsv"), kHeader + "a.ply\tmug\t0\tok\t+Z\t2,0,0,0,1,0,0,0,1\t1\t1\t\t\t\t\t\t\n");
  EXPECT_NE(expectInputError(dir.file("m.tsv")).find("not a rotation"), std::string::npos);
}

TEST(DatasetManifest, WrongFieldCountAndBadNumberAreErrors)
{
  TempDir dir;
  writeFile(dir.file("short.tsv"), kHeader + "a.ply\tmug\n");
  EXPECT_NE(expectInputError(dir.file("short.tsv")).find("tab-separated fields"), std::string::npos);
  writeFile(dir.file("nan.tsv"), kHeader + "a.ply\tmug\t0\tok\t+Z\t1,0,0,0,1,0,0,0,1\tabc\t1\t\t\t\t\t\t\n");
  EXPECT_NE(expectInputError(dir.file("nan.tsv")).find("scale_to_m"), std::string::npos);
}

// Found by fuzz_dataset_manifest: a row with an empty label was read as an object of class "".
TEST(DatasetManifest, EmptyLabelIsAnError)
{
  TempDir dir;
  writeFile(dir.file("m.tsv"), kHeader + "a.ply\t\t0\tok\t+Z\t1,0,0,0,1,0,0,0,1\t1\t1\t\t\t\t\t\t\n");
  const std::string message = expectInputError(dir.file("m.tsv"));
  EXPECT_NE(message.find("label"), std::string::npos) << message;
  EXPECT_NE(message.find("empty"), std::string::npos) << message;
}
