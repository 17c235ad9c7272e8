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

namespace
{
const std::string kViewsHeader =
    "file\tcategory\tinstance\tview\tn_points\tlabel\tambiguous\toccluded\theight_m\twidth_m\t"
    "up_normal_camera\tcamera_in_table_frame\tnote\n";

std::string
viewRow(const std::string& file, const std::string& category, const std::string& instance,
        const std::string& label, const std::string& ambiguous = "0")
{
  return file + "\t" + category + "\t" + instance + "\t1_6\t2129\t" + label + "\t" + ambiguous +
         "\t0\t0.068\t0.064\t-0.00750 -0.99995 0.00646\t-0.7553 0.0000 0.1421\ta view\n";
}

/** A real_segments row with the given note (the object's name comes from it). */
std::string
noteRow(const std::string& file, const std::string& label, const std::string& note)
{
  std::string r = row(file, label);
  return r.substr(0, r.rfind('\t') + 1) + note + "\n";
}
}  // namespace

TEST(RealViewManifest, ReadsCategoryInstanceAndViewIntoTheInstanceKey)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kViewsHeader + viewRow("coffee_mug_1_1_6.pcd", "coffee_mug", "1", "mug") +
                      viewRow("coffee_mug_1_2_9.pcd", "coffee_mug", "1", "mug_hidden_handle") +
                      viewRow("water_bottle_2_1_3.pcd", "water_bottle", "2", "bottle"));
  const auto rows = pcl_grasp::readRealSegmentManifest(path);
  ASSERT_EQ(rows.size(), 3u);
  const std::string set = dir.path().filename().string();
  EXPECT_EQ(rows[0].set, set);
  EXPECT_EQ(rows[0].category, "coffee_mug");
  EXPECT_EQ(rows[0].instance, 1);
  EXPECT_EQ(rows[0].view, "1_6");
  EXPECT_EQ(rows[0].n_points, 2129u);
  EXPECT_FLOAT_EQ(rows[0].camera_in_table_frame.z(), 0.1421f);
  EXPECT_EQ(rows[0].instance_key, set + "/coffee_mug_1");
  EXPECT_EQ(rows[1].instance_key, set + "/coffee_mug_1");
  EXPECT_TRUE(rows[1].hasHiddenHandle());
  EXPECT_EQ(rows[2].instance_key, set + "/water_bottle_2");
  EXPECT_EQ(rows[2].scene, "");
  EXPECT_EQ(rows[2].object_id, 0);
}

TEST(RealViewManifest, MalformedInstanceOrMissingCategoryNamesFileLineAndColumn)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kViewsHeader + viewRow("a.pcd", "ball", "1", "other") +
                      viewRow("b.pcd", "ball", "one", "other"));
  expectError(path, {path + ":3:", "instance", "'one'"});
  writeFile(path, kViewsHeader + viewRow("a.pcd", "", "1", "other"));
  expectError(path, {path + ":2:", "category", "empty"});
  writeFile(path, "file\tinstance\tlabel\na.pcd\t1\tother\n");
  expectError(path, {path, "'category'"});
}

TEST(RealSegmentManifest, ThePhysicalObjectComesFromTheNote)
{
  using pcl_grasp::physicalObjectFromNote;
  EXPECT_EQ(physicalObjectFromNote("white bowl, upright"), "white bowl");
  EXPECT_EQ(physicalObjectFromNote("White Bowl upside-down (dome with foot ring)"), "white bowl");
  EXPECT_EQ(physicalObjectFromNote("yellow plastic bowl/pot with two tab handles, upside-down"),
            "yellow plastic bowl/pot");
  EXPECT_EQ(physicalObjectFromNote("round cookie tin lying on its side (standing on its rim)"),
            "round cookie tin");
  EXPECT_EQ(physicalObjectFromNote("tea canister; stacked"), "tea canister");
  EXPECT_EQ(physicalObjectFromNote("upright, nothing else"), "");
  EXPECT_EQ(physicalObjectFromNote(""), "");
}

TEST(RealSegmentManifest, OneInstancePerPhysicalObjectNamedByTheNotes)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kHeader + noteRow("a.pcd", "plate", "white bowl, upright") +
                      noteRow("b.pcd", "plate", "white bowl upside-down") +
                      noteRow("c.pcd", "bottle", "tea canister, upright") +
                      noteRow("d.pcd", "bottle", "tea canister lid (tin)") +
                      noteRow("e.pcd", "bottle", "round cookie tin lying on its side") +
                      noteRow("f.pcd", "mug_hidden_handle", "white mug with a band, upright"));
  const auto rows = pcl_grasp::readRealSegmentManifest(path);
  ASSERT_EQ(rows.size(), 6u);
  const std::string set = dir.path().filename().string();
  EXPECT_EQ(rows[0].instance_key, set + "/white bowl");
  EXPECT_EQ(rows[1].instance_key, set + "/white bowl");
  EXPECT_EQ(rows[2].instance_key, set + "/tea canister");
  // A name that extends another by whole words is the same object, described at more length.
  EXPECT_EQ(rows[3].instance_key, set + "/tea canister");
  EXPECT_EQ(rows[4].instance_key, set + "/round cookie tin");
  EXPECT_EQ(rows[5].instance_key, set + "/white mug");
  EXPECT_EQ(rows[0].instance, -1);
}

TEST(RealSegmentManifest, ANoteNamingNoObjectMakesTheWholeSetOneInstance)
{
  TempDir dir;
  const std::string path = dir.file("manifest.tsv");
  writeFile(path, kHeader + noteRow("a.pcd", "plate", "white bowl, upright") +
                      noteRow("b.pcd", "bottle", ""));
  const auto rows = pcl_grasp::readRealSegmentManifest(path);
  ASSERT_EQ(rows.size(), 2u);
  const std::string set = dir.path().filename().string();
  EXPECT_EQ(rows[0].instance_key, set);
  EXPECT_EQ(rows[1].instance_key, set);
}
