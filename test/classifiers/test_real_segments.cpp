#include <pcl_grasp/classifiers/real_segments.h>
#include <pcl_grasp/core/errors.h>

#include <test_support.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
const std::string kHeader =
    "file\tscene\tsplit\tobject_id\tn_points\tlabel\tambiguous\toccluded\theight_m\twidth_m\t"
    "up_normal_camera\tcamera_in_table_frame\tnote\n";

std::string
row(const std::string& file, const std::string& label, const std::string& ambiguous = "0",
    const std::string& n_points = "3")
{
  return file + "\tscenes/a.pcd\tlearn\t2\t" + n_points + "\t" + label + "\t" + ambiguous +
         "\t1\t0.071\t0.191\t0.00186 -0.82444 -0.56594\t-0.5054 0.0000 0.5939\ta note\n";
}

/** Expects readRealSegmentManifest to throw InputError whose message contains every part. */
void
expectError(const std::string& path, const std::vector<std::string>& parts)
{
  try {
    pcl_grasp::readRealSegmentManifest(path);
    ADD_FAILURE() << "no error for " << path;
  }
  catch (const pcl_grasp::InputError& e) {
    for (const auto& part : parts)
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
          << "'" << e.what() << "' lacks '" << part << "'";
  }
}
}  // namespace

TEST(RealSegmentManifest, ParsesEveryColumn)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kHeader + row("a_obj2.pcd", "bottle") + "\n" +
                      row("a_obj5.pcd", "mug_hidden_handle", "1"));
  const auto rows = pcl_grasp::readRealSegmentManifest(path);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].file, "a_obj2.pcd");
  EXPECT_EQ(rows[0].path, (dir.path() / "a_obj2.pcd").string());
  EXPECT_EQ(rows[0].scene, "scenes/a.pcd");
  EXPECT_EQ(rows[0].split, "learn");
  EXPECT_EQ(rows[0].object_id, 2);
  EXPECT_EQ(rows[0].n_points, 3u);
  EXPECT_EQ(rows[0].label, "bottle");
  EXPECT_FALSE(rows[0].ambiguous);
  EXPECT_TRUE(rows[0].occluded);
  EXPECT_DOUBLE_EQ(rows[0].height_m, 0.071);
  EXPECT_DOUBLE_EQ(rows[0].width_m, 0.191);
  EXPECT_FLOAT_EQ(rows[0].up_normal_camera.y(), -0.82444f);
  EXPECT_FLOAT_EQ(rows[0].camera_in_table_frame.x(), -0.5054f);
  EXPECT_FLOAT_EQ(rows[0].camera_in_table_frame.z(), 0.5939f);
  EXPECT_EQ(rows[0].note, "a note");
  EXPECT_TRUE(rows[0].isScorable());
  EXPECT_EQ(rows[1].classLabel(), "mug");
  EXPECT_TRUE(rows[1].hasHiddenHandle());
  EXPECT_FALSE(rows[1].isScorable());
}

TEST(RealSegmentManifest, MalformedRowNamesFileLineAndColumn)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kHeader + row("a.pcd", "bottle") + row("b.pcd", "plate", "yes"));
  expectError(path, {path + ":3:", "ambiguous", "'yes'"});
  writeFile(path, kHeader + row("a.pcd", "bottle", "0", "-4"));
  expectError(path, {path + ":2:", "n_points"});
  writeFile(path, kHeader + "a.pcd\tbottle\n");
  expectError(path, {path + ":2:", "expected 13 tab-separated fields, got 2"});
  std::string bad_vector = row("a.pcd", "bottle");
  bad_vector.replace(bad_vector.find("-0.5054 0.0000 0.5939"), 21, "-0.5054 0.0000");
  writeFile(path, kHeader + bad_vector);
  expectError(path, {path + ":2:", "camera_in_table_frame", "expected 3"});
}

TEST(RealSegmentManifest, MissingFileOrColumnIsAnError)
{
  TempDir dir;
  expectError(dir.file("none.tsv"), {dir.file("none.tsv"), "cannot open"});
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, "file\tscene\nx.pcd\ts\n");
  expectError(path, {path, "'label'"});
}

TEST(RealSegment, LoadsPointsWithTheCameraAsSensorOrigin)
{
  TempDir dir;
  writeFile(dir.file("a_obj2.pcd"),
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
            "0.01 0 0\n0 0.02 0.05\n-0.01 0 0.1\n");
  writeFile(dir.file("manifest.tsv"), kHeader + row("a_obj2.pcd", "bottle"));
  const auto rows = pcl_grasp::readRealSegmentManifest(dir.file("manifest.tsv"));
  ASSERT_EQ(rows.size(), 1u);
  const auto cloud = pcl_grasp::loadRealSegment(rows[0]);
  ASSERT_EQ(cloud->size(), 3u);
  EXPECT_FLOAT_EQ((*cloud)[1].y, 0.02f);
  EXPECT_FLOAT_EQ((*cloud)[2].z, 0.1f);
  EXPECT_FLOAT_EQ(cloud->sensor_origin_.x(), -0.5054f);
  EXPECT_FLOAT_EQ(cloud->sensor_origin_.z(), 0.5939f);
}

TEST(RealSegment, TheFilesViewpointIsTheCameraAndMustAgreeWithTheManifest)
{
  TempDir dir;
  const std::string head =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 1\nHEIGHT 1\n";
  const std::string tail = "\nPOINTS 1\nDATA ascii\n0.01 0 0\n";
  // Within the manifest's 0.1 mm rounding: the file's position, to the float.
  writeFile(dir.file("a_obj2.pcd"), head + "VIEWPOINT -0.505445 0 0.593876 1 0 0 0" + tail);
  writeFile(dir.file("b_obj2.pcd"), head + "VIEWPOINT -0.4 0 0.593876 1 0 0 0" + tail);
  writeFile(dir.file("manifest.tsv"),
            kHeader + row("a_obj2.pcd", "bottle", "0", "1") + row("b_obj2.pcd", "bottle", "0", "1"));
  const auto rows = pcl_grasp::readRealSegmentManifest(dir.file("manifest.tsv"));
  ASSERT_EQ(rows.size(), 2u);
  const auto cloud = pcl_grasp::loadRealSegment(rows[0]);
  EXPECT_EQ(cloud->sensor_origin_.x(), -0.505445f);
  EXPECT_EQ(cloud->sensor_origin_.z(), 0.593876f);
  try {
    pcl_grasp::loadRealSegment(rows[1]);
    FAIL() << "no InputError";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("its VIEWPOINT puts the camera at"), std::string::npos);
  }
}

TEST(RealSegment, PointCountDifferentFromTheManifestIsAnInputError)
{
  TempDir dir;
  writeFile(dir.file("a_obj2.pcd"),
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            "WIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n"
            "0.01 0 0\n0 0.02 0.05\n");
  writeFile(dir.file("manifest.tsv"), kHeader + row("a_obj2.pcd", "bottle"));
  const auto rows = pcl_grasp::readRealSegmentManifest(dir.file("manifest.tsv"));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_THROW(pcl_grasp::loadRealSegment(rows[0]), pcl_grasp::InputError);
}

TEST(RealSegment, MissingPcdIsAnInputError)
{
  pcl_grasp::RealSegmentEntry entry;
  entry.path = "/nonexistent/a.pcd";
  EXPECT_THROW(pcl_grasp::loadRealSegment(entry), pcl_grasp::InputError);
}
