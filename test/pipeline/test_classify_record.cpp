#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/pipeline/classify_record.h>
#include <pcl_grasp/pipeline/result_json.h>

#include <gtest/gtest.h>

using pcl_grasp::ClassifyRecord;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
// As pcl_grasp_classify prints it.
const std::string kMugLine =
    "{\"file\":\"objects/mug.ply\",\"expected\":\"mug\",\"class\":\"mug\",\"rejected\":false,"
    "\"margins\":{\"bottle\":-1.2,\"plate\":-1.1,\"mug\":1.3},\"grasp\":{\"position\":[0.07,0,"
    "0.05],\"approach\":[-1,0,0],\"closing\":[0,1,0],\"width\":0.012,\"score\":0.9,\"strategy\":"
    "\"mug_handle\",\"feasible\":true},\"timings_ms\":{\"voxel_grid\":1.5,\"total\":20},"
    "\"warnings\":[\"one\"],\"points\":{\"input\":5000,\"filtered\":3000}}";
const std::string kNoGraspLine =
    "{\"file\":\"objects/box.ply\",\"class\":\"unknown\",\"rejected\":true,\"margins\":{"
    "\"bottle\":-0.2},\"grasp\":null,\"timings_ms\":{},\"warnings\":[]}";
}  // namespace

TEST(ClassifyRecord, ParsesAClassifyLine)
{
  const ClassifyRecord record = ClassifyRecord::parse(kMugLine);
  EXPECT_EQ(record.file, "objects/mug.ply");
  EXPECT_EQ(record.expected, "mug");
  EXPECT_EQ(record.label, "mug");
  EXPECT_FALSE(record.rejected);
  EXPECT_EQ(record.classes, (std::vector<std::string>{"bottle", "plate", "mug"}));
  EXPECT_EQ(record.margins, (std::vector<double>{-1.2, -1.1, 1.3}));
  ASSERT_TRUE(record.has_grasp);
  EXPECT_TRUE(record.grasp.position.isApprox(Eigen::Vector3f(0.07f, 0.f, 0.05f)));
  EXPECT_TRUE(record.grasp.approach().isApprox(-Eigen::Vector3f::UnitX()));
  EXPECT_TRUE(record.grasp.axis().isApprox(-Eigen::Vector3f::UnitZ()));
  EXPECT_FLOAT_EQ(record.grasp.width, 0.012f);
  EXPECT_EQ(record.grasp.strategy, "mug_handle");
  EXPECT_TRUE(record.grasp.feasible);
  ASSERT_EQ(record.timings_ms.size(), 2u);
  EXPECT_EQ(record.timings_ms[1].first, "total");
  EXPECT_EQ(record.warnings, (std::vector<std::string>{"one"}));
}

TEST(ClassifyRecord, NullGraspAndApplyTo)
{
  const ClassifyRecord record = ClassifyRecord::parse(kNoGraspLine);
  EXPECT_FALSE(record.has_grasp);
  EXPECT_TRUE(record.rejected);
  pcl_grasp::PipelineResult result;
  result.label = "mug";
  result.has_grasp = true;
  result.warnings = {"old"};
  record.applyTo(result);
  EXPECT_EQ(result.label, "unknown");
  EXPECT_TRUE(result.rejected);
  EXPECT_FALSE(result.has_grasp);
  EXPECT_TRUE(result.warnings.empty());
  EXPECT_EQ(result.margins, (std::vector<double>{-0.2}));
}

TEST(ClassifyRecord, BadLinesAreInputErrors)
{
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":"), pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"file\":\"a\",\"error\":\"cannot read\"}"),
               pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":\"mug\",\"grasp\":null}"), pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":\"mug\",\"margins\":{\"mug\":\"x\"},"
                                     "\"grasp\":null}"),
               pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":\"mug\",\"margins\":{},\"grasp\":{\"position\":"
                                     "[1,2],\"approach\":[1,0,0],\"closing\":[0,1,0],\"width\":0}}"),
               pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":\"mug\",\"margins\":{},\"grasp\":null,"
                                     "\"sensor_origin\":[null,0,1]}"),
               pcl_grasp::InputError);
  EXPECT_THROW(ClassifyRecord::parse("{\"class\":\"mug\",\"margins\":{},\"grasp\":null,"
                                     "\"sensor_origin\":[0,1]}"),
               pcl_grasp::InputError);
}

// Boost.PropertyTree's JSON parser recursed once per level and overflowed the stack (a segfault)
// at ~100,000 levels; nesting is now checked first, counting only brackets outside strings.
TEST(ClassifyRecord, DeeplyNestedJsonIsAnInputErrorNotACrash)
{
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    ClassifyRecord::parse(deep, "deep.json");
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_STREQ(e.what(), "deep.json: JSON nested deeper than 64 levels");
  }
  const std::string levels64 = std::string(64, '[') + std::string(64, ']');
  try {
    ClassifyRecord::parse(levels64, "ok.json");
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("nested"), std::string::npos) << e.what();
  }
  // Brackets inside strings (with escaped quotes) do not count.
  const std::string in_string =
      kMugLine.substr(0, kMugLine.size() - 1) + ",\"note\":\"\\\"" + std::string(100, '[') + "\"}";
  EXPECT_EQ(ClassifyRecord::parse(in_string).label, "mug");
}

TEST(ClassifyRecord, FindsTheLineOfAFileByItsName)
{
  TempDir dir;
  writeFile(dir.file("out.jsonl"), kMugLine + "\n" + kNoGraspLine + "\n");
  EXPECT_EQ(pcl_grasp::findClassifyRecord(dir.file("out.jsonl"), "objects/box.ply").label,
            "unknown");
  EXPECT_EQ(pcl_grasp::findClassifyRecord(dir.file("out.jsonl"), "/data/other/mug.ply").label,
            "mug");
  EXPECT_THROW(pcl_grasp::findClassifyRecord(dir.file("out.jsonl"), "bowl.ply"),
               pcl_grasp::InputError);
  EXPECT_THROW(pcl_grasp::findClassifyRecord(dir.file("missing.jsonl"), "mug.ply"),
               pcl_grasp::InputError);
  // A single line is taken whatever its file.
  writeFile(dir.file("one.jsonl"), kMugLine + "\n");
  EXPECT_EQ(pcl_grasp::findClassifyRecord(dir.file("one.jsonl"), "bowl.ply").label, "mug");
}

TEST(ClassifyRecord, ReadsBackWhatResultJsonWrites)
{
  pcl_grasp::PipelineResult result;
  result.label = "bottle";
  result.classes = {"bottle", "plate", "mug"};
  result.margins = {0.75, -1.5, -1.25};
  result.has_grasp = true;
  result.grasp.position = Eigen::Vector3f(0.25f, -0.5f, 0.125f);
  result.grasp.frame =
      pcl_grasp::Grasp::makeFrame(Eigen::Vector3f(0.f, 1.f, 0.f), Eigen::Vector3f::UnitX());
  result.grasp.width = 0.0625f;
  result.grasp.strategy = "bottle_side";
  result.grasp.feasible = false;
  result.sensor_origin = Eigen::Vector3f(-0.75f, 0.f, 0.5f);
  result.warnings = {"w"};
  const ClassifyRecord record =
      ClassifyRecord::parse(pcl_grasp::resultJson(result, {"a.pcd", "bottle", {}}));
  EXPECT_EQ(record.file, "a.pcd");
  EXPECT_EQ(record.label, "bottle");
  EXPECT_EQ(record.margins, result.margins);
  ASSERT_TRUE(record.has_grasp);
  EXPECT_EQ(record.grasp.position, result.grasp.position);
  EXPECT_TRUE(record.grasp.frame.isApprox(result.grasp.frame));
  EXPECT_FLOAT_EQ(record.grasp.width, 0.0625f);
  EXPECT_FALSE(record.grasp.feasible);
  ASSERT_TRUE(record.sensor_origin.has_value());
  EXPECT_EQ(*record.sensor_origin, *result.sensor_origin);
  EXPECT_FALSE(ClassifyRecord::parse(kMugLine).sensor_origin.has_value());
}

TEST(ClassifyRecord, ReadsEveryLineOfAnOutputFileWithItsErrors)
{
  TempDir dir;
  writeFile(dir.file("out.jsonl"),
            kMugLine + "\n\n{\"file\":\"bad.pcd\",\"error\":\"truncated\"}\n" + kNoGraspLine + "\n");
  const auto lines = pcl_grasp::readClassifyLines(dir.file("out.jsonl"));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].file, "objects/mug.ply");
  EXPECT_EQ(lines[0].record.label, "mug");
  EXPECT_EQ(lines[1].file, "bad.pcd");
  EXPECT_EQ(lines[1].error, "truncated");
  EXPECT_EQ(lines[2].record.label, "unknown");
  writeFile(dir.file("nofile.jsonl"), "{\"class\":\"mug\"}\n");
  EXPECT_THROW(pcl_grasp::readClassifyLines(dir.file("nofile.jsonl")), pcl_grasp::InputError);
}
