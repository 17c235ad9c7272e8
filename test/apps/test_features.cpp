#include "test_support.h"

#include <pcl_grasp/features/signature_estimator.h>
#include <pcl_grasp/io/ply_writer.h>
#include <pcl_grasp/synthetic/household_objects.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

using pcl_grasp_test::readFile;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
using Result = pcl_grasp_test::AppRun;

/** Runs the app with stdout and stderr apart. */
Result
features(const TempDir& dir, const std::string& arguments)
{
  return pcl_grasp_test::runApp(dir, "pcl_grasp_features", arguments);
}

std::vector<std::string>
split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator))
    parts.push_back(part);
  return parts;
}

/** A synthetic object as <kind>.ply, its points mapped by file_from_upright. */
std::string
writeObject(const TempDir& dir, const std::string& kind,
            const Eigen::Matrix3f& file_from_upright = Eigen::Matrix3f::Identity())
{
  auto mesh = pcl_grasp::synthetic::makeObject(kind);
  mesh.transform(Eigen::Affine3f(file_from_upright));
  const std::string path = dir.file(kind + ".ply");
  pcl_grasp::io::writePlyMesh(path, mesh);
  return path;
}

std::string
expectedHeader(const std::string& signature, bool label = false)
{
  std::string header = label ? "file,label" : "file";
  for (const auto& name : pcl_grasp::makeSignatureEstimator(signature)->entryNames())
    header += "," + name;
  return header + ",microseconds";
}

/** Parses a whole field as a number, failing the test otherwise. */
double
number(const std::string& field)
{
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(field, &used);
  }
  catch (const std::exception&) {
    ADD_FAILURE() << "not a number: '" << field << "'";
  }
  EXPECT_EQ(used, field.size()) << field;
  return value;
}
}  // namespace

TEST(FeaturesApp, OursGivesAHeaderAndOneRowOfValuesInZeroOnePerFile)
{
  TempDir dir;
  const std::string mug = writeObject(dir, "mug"), bottle = writeObject(dir, "bottle");
  const Result r = features(dir, "--points 2000 '" + mug + "' '" + bottle + "'");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.err, "");
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 3u) << r.out;
  EXPECT_EQ(lines[0], expectedHeader("ours"));
  const std::vector<std::string> files = {mug, bottle};
  for (std::size_t row = 0; row < 2; ++row) {
    const auto fields = split(lines[row + 1], ',');
    ASSERT_EQ(fields.size(), 16u) << lines[row + 1];
    EXPECT_EQ(fields[0], files[row]);
    for (std::size_t i = 1; i <= 14; ++i) {
      const double v = number(fields[i]);
      EXPECT_GE(v, 0.0) << i;
      EXPECT_LE(v, 1.0) << i;
    }
    EXPECT_GE(number(fields[15]), 0.0);
    EXPECT_EQ(fields[15].find_first_not_of("0123456789"), std::string::npos) << fields[15];
  }
}

TEST(FeaturesApp, MissingFileIsAnErrorLineAndExitOneWhileTheGoodRowIsWritten)
{
  TempDir dir;
  const std::string mug = writeObject(dir, "mug"), missing = dir.file("no_such_file.ply");
  const std::string csv = dir.file("out.csv");
  const Result r =
      features(dir, "--points 1000 -o '" + csv + "' '" + missing + "' '" + mug + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("pcl_grasp_features: error: " + missing + ": ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const auto lines = split(readFile(csv), '\n');
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], expectedHeader("ours"));
  EXPECT_EQ(lines[1].rfind(mug + ",", 0), 0u) << lines[1];
}

TEST(FeaturesApp, EsfSignatureGivesSixHundredFortyColumnsPlusTwo)
{
  TempDir dir;
  const std::string mug = writeObject(dir, "mug");
  const Result r = features(dir, "--points 1000 --signature esf '" + mug + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], expectedHeader("esf"));
  EXPECT_EQ(split(lines[0], ',').size(), 642u);
  const auto fields = split(lines[1], ',');
  ASSERT_EQ(fields.size(), 642u);
  double sum = 0.0;
  for (std::size_t i = 1; i <= 640; ++i)
    sum += number(fields[i]);
  EXPECT_NEAR(sum, 1.0, 1e-3);  // %.6g rounding of 640 values
}

TEST(FeaturesApp, ConcatenatedSignatureHasThePartsColumns)
{
  TempDir dir;
  const std::string mug = writeObject(dir, "mug");
  const Result r = features(dir, "--points 1000 --signature ours+vfh '" + mug + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], expectedHeader("ours+vfh"));
  EXPECT_EQ(split(lines[1], ',').size(), 1u + 14u + 308u + 1u);
}

TEST(FeaturesApp, UnknownSignatureIsAnErrorListingTheKnownOnes)
{
  TempDir dir;
  const std::string mug = writeObject(dir, "mug");
  const Result r = features(dir, "--signature no_such_signature '" + mug + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("pcl_grasp_features: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("no_such_signature"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("esf"), std::string::npos) << r.err;
}

TEST(FeaturesApp, UpAxisOptionUndoesTheFileRotation)
{
  TempDir upright_dir, lying_dir;
  const std::string upright = writeObject(upright_dir, "bottle");
  // The file's +Y is the bottle's top: file = rotation^T * upright for the +Y row rotation.
  const Eigen::Matrix3f file_from_upright =
      Eigen::AngleAxisf(static_cast<float>(-M_PI / 2), Eigen::Vector3f::UnitX()).matrix();
  const std::string lying = writeObject(lying_dir, "bottle", file_from_upright);
  const Result a = features(upright_dir, "--points 1000 '" + upright + "'");
  const Result b = features(lying_dir, "--points 1000 --up +Y '" + lying + "'");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const auto row_a = split(split(a.out, '\n').at(1), ',');
  const auto row_b = split(split(b.out, '\n').at(1), ',');
  ASSERT_EQ(row_a.size(), row_b.size());
  for (std::size_t i = 1; i + 1 < row_a.size(); ++i)
    EXPECT_NEAR(number(row_b[i]), number(row_a[i]), 1e-3) << "column " << i;
}

TEST(FeaturesApp, ManifestAddsTheLabelColumnAndAppliesItsRotation)
{
  TempDir upright_dir, dir;
  const Result upright = features(upright_dir, "--points 1000 '" +
                                                   writeObject(upright_dir, "bottle") + "'");
  ASSERT_EQ(upright.status, 0) << upright.err;
  // Lying with its top on file +Y, the manifest's R for "+Y" stands it up again.
  writeObject(dir, "bottle",
              Eigen::AngleAxisf(static_cast<float>(-M_PI / 2), Eigen::Vector3f::UnitX()).matrix());
  const std::string manifest = dir.file("manifest.tsv");
  writeFile(manifest, "path\tlabel\tR\tscale_to_m\n"
                      "bottle.ply\tbottle\t1,0,0,0,0,-1,0,1,0\t1\n");
  const Result r = features(dir, "--points 1000 --manifest '" + manifest + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = split(r.out, '\n');
  ASSERT_EQ(lines.size(), 2u) << r.out;
  EXPECT_EQ(lines[0], expectedHeader("ours", true));
  EXPECT_EQ(lines[1].rfind("bottle.ply,bottle,", 0), 0u) << lines[1];
  const auto row = split(lines[1], ','), expected = split(split(upright.out, '\n').at(1), ',');
  ASSERT_EQ(row.size(), expected.size() + 1);
  for (std::size_t i = 1; i + 1 < expected.size(); ++i)
    EXPECT_NEAR(number(row[i + 1]), number(expected[i]), 1e-3) << "column " << i;
}

TEST(FeaturesApp, ManifestWithFileArgumentsIsAnError)
{
  TempDir dir;
  const std::string manifest = dir.file("manifest.tsv");
  writeFile(manifest, "path\tlabel\tR\tscale_to_m\n");
  const Result r = features(dir, "--manifest '" + manifest + "' extra.ply");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--manifest"), std::string::npos) << r.err;
}
