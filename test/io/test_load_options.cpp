#include "io_test_helpers.h"

#include <pcl_grasp/io/load_options.h>

#include <Eigen/LU>
#include <gtest/gtest.h>

using namespace pcl_grasp;
using namespace pcl_grasp_test;

TEST(LoadOptions, ParsesUnitNamesAndFactors)
{
  EXPECT_DOUBLE_EQ(io::parseUnitScale("m"), 1.0);
  EXPECT_DOUBLE_EQ(io::parseUnitScale("mm"), 0.001);
  EXPECT_DOUBLE_EQ(io::parseUnitScale("CM"), 0.01);
  EXPECT_DOUBLE_EQ(io::parseUnitScale("0.0254"), 0.0254);
  EXPECT_DOUBLE_EQ(io::parseUnitScale(" 2.5 "), 2.5);
}

TEST(LoadOptions, RejectsBadUnits)
{
  for (const std::string bad : {"", "km", "0", "-1", "nan", "inf", "1e999", "3 mm"})
    EXPECT_PARAMETER_ERROR(io::parseUnitScale(bad), "unit scale '" + bad + "'");
}

TEST(LoadOptions, UpAxisRotationMapsTheAxisToPlusZ)
{
  const std::pair<const char*, Eigen::Vector3f> cases[] = {
      {"+X", Eigen::Vector3f::UnitX()}, {"-X", -Eigen::Vector3f::UnitX()},
      {"+Y", Eigen::Vector3f::UnitY()}, {"-Y", -Eigen::Vector3f::UnitY()},
      {"+Z", Eigen::Vector3f::UnitZ()}, {"-Z", -Eigen::Vector3f::UnitZ()}};
  for (const auto& [up, axis] : cases) {
    SCOPED_TRACE(up);
    const Eigen::Matrix3f r = io::upAxisRotation(up);
    EXPECT_TRUE((r * axis).isApprox(Eigen::Vector3f::UnitZ()));
    EXPECT_TRUE((r * r.transpose()).isApprox(Eigen::Matrix3f::Identity()));
    EXPECT_FLOAT_EQ(r.determinant(), 1.f);
  }
}

TEST(LoadOptions, UpAxisRotationReproducesTheManifestConvention)
{
  // R column of /work/shared/datasets/manifest.tsv for rows with up = +Y, -Z, +X, -X, +Z.
  const std::pair<const char*, const char*> rows[] = {{"+Y", "1,0,0,0,0,-1,0,1,0"},
                                                      {"-Z", "1,0,0,0,-1,0,0,0,-1"},
                                                      {"+X", "0,1,0,0,0,1,1,0,0"},
                                                      {"-X", "0,1,0,0,0,-1,-1,0,0"},
                                                      {"+Z", "1,0,0,0,1,0,0,0,1"}};
  for (const auto& [up, r] : rows) {
    SCOPED_TRACE(up);
    EXPECT_EQ(io::upAxisRotation(up), io::parseRotation(r));
  }
}

TEST(LoadOptions, UpAxisAcceptsLowerCaseAndAMissingSign)
{
  EXPECT_EQ(io::upAxisRotation("y"), io::upAxisRotation("+Y"));
  EXPECT_EQ(io::upAxisRotation("-z"), io::upAxisRotation("-Z"));
}

TEST(LoadOptions, RejectsABadUpAxis)
{
  EXPECT_PARAMETER_ERROR(io::upAxisRotation("up"), "up axis 'up'");
  EXPECT_PARAMETER_ERROR(io::upAxisRotation("+W"), "up axis '+W'");
}

TEST(LoadOptions, ParsesARowMajorRotation)
{
  // A tilted row from the manifest (rotation about X by about 96 degrees, and a little about Z).
  const Eigen::Matrix3f r = io::parseRotation(
      "0.999833,-0.016345,0.008229,0.000000,0.449663,0.893198,-0.018300,-0.893049,0.449587");
  EXPECT_FLOAT_EQ(r(0, 1), -0.016345f);
  EXPECT_FLOAT_EQ(r(1, 2), 0.893198f);
  EXPECT_FLOAT_EQ(r(2, 0), -0.0183f);
}

TEST(LoadOptions, RejectsRotationsThatAreNotNineFiniteNumbers)
{
  EXPECT_PARAMETER_ERROR(io::parseRotation("1,0,0,0,1,0,0,0"),
                         "expected 9 comma-separated numbers, found 8");
  EXPECT_PARAMETER_ERROR(io::parseRotation("1,0,0,0,1,0,0,0,nan"),
                         "entry 8 'nan' is not a finite number");
  EXPECT_PARAMETER_ERROR(io::parseRotation("1,0,0,0,one,0,0,0,1"), "entry 4 'one'");
}

TEST(LoadOptions, RejectsMatricesThatAreNotProperRotations)
{
  EXPECT_PARAMETER_ERROR(io::parseRotation("2,0,0,0,1,0,0,0,1"), "not a rotation");
  EXPECT_PARAMETER_ERROR(io::parseRotation("-1,0,0,0,1,0,0,0,1"), "not a rotation");  // mirror
  EXPECT_PARAMETER_ERROR(io::parseRotation("1,0.01,0,0,1,0,0,0,1"), "not a rotation");
}

TEST(LoadOptions, ParsesThreeFiniteNumbersAsAVector)
{
  const Eigen::Vector3f v = io::parseVector3(" -0.5, 0.25 ,1e-3", "--sensor-origin");
  EXPECT_EQ(v, Eigen::Vector3f(-0.5f, 0.25f, 0.001f));
  EXPECT_PARAMETER_ERROR(io::parseVector3("1,2", "--sensor-origin"),
                         "--sensor-origin '1,2': expected 3 comma-separated numbers, found 2");
  EXPECT_PARAMETER_ERROR(io::parseVector3("1,2,3,4", "--sensor-origin"), "found 4");
  EXPECT_PARAMETER_ERROR(io::parseVector3("1,inf,3", "--sensor-origin"),
                         "entry 1 'inf' is not a finite number");
  EXPECT_PARAMETER_ERROR(io::parseVector3("1,,3", "--sensor-origin"), "entry 1 ''");
  EXPECT_PARAMETER_ERROR(io::parseVector3("1e39,0,0", "--sensor-origin"), "range of a float");
}

TEST(LoadOptions, UpDirectionIsAnAxisNameOrANormalisedVector)
{
  EXPECT_EQ(io::parseUpDirection("+Y"), Eigen::Vector3f::UnitY());
  EXPECT_EQ(io::parseUpDirection("-z"), -Eigen::Vector3f::UnitZ());
  // The up_normal_camera of a real segment: already unit, kept (to float rounding).
  const Eigen::Vector3f camera_up = io::parseUpDirection("0.002,-0.824,-0.566");
  const Eigen::Vector3d expected = Eigen::Vector3d(0.002, -0.824, -0.566).normalized();
  EXPECT_NEAR(camera_up.x(), expected.x(), 1e-7);
  EXPECT_NEAR(camera_up.y(), expected.y(), 1e-7);
  EXPECT_NEAR(camera_up.z(), expected.z(), 1e-7);
  EXPECT_EQ(io::parseUpDirection("0,0,5"), Eigen::Vector3f::UnitZ());
  EXPECT_PARAMETER_ERROR(io::parseUpDirection("0,0,0"), "up direction '0,0,0': has no length");
  EXPECT_PARAMETER_ERROR(io::parseUpDirection("0,nan,1"), "is not a finite number");
  EXPECT_PARAMETER_ERROR(io::parseUpDirection("up"), "up axis 'up'");
}

TEST(LoadOptions, ValidatesEachField)
{
  io::LoadOptions options;
  EXPECT_NO_THROW(io::validateLoadOptions(options));
  options.scale_to_m = 0.0;
  EXPECT_PARAMETER_ERROR(io::validateLoadOptions(options), "LoadOptions::scale_to_m");
  options = {};
  options.rotation(0, 0) = -1.f;
  EXPECT_PARAMETER_ERROR(io::validateLoadOptions(options), "LoadOptions::rotation");
  options = {};
  options.mesh_points = 0;
  EXPECT_PARAMETER_ERROR(io::validateLoadOptions(options), "LoadOptions::mesh_points");
}

TEST(LoadOptions, TransformScalesAndRotatesPointsAndRotatesNormals)
{
  io::Geometry geometry;
  geometry.points = {{10, 20, 30}};
  geometry.normals = {{0, 1, 0}};
  io::LoadOptions options;
  options.scale_to_m = 0.001;
  options.rotation = io::upAxisRotation("+Y");  // (x, y, z) -> (x, -z, y)
  io::transformGeometry(geometry, options);
  EXPECT_TRUE(geometry.points[0].isApprox(Eigen::Vector3f(0.010f, -0.030f, 0.020f)));
  EXPECT_TRUE(geometry.normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));
}
