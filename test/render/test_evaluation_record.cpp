#include "test_support.h"

#include <pcl_grasp/core/errors.h>
#include <pcl_grasp/render/evaluation_record.h>

#include <gtest/gtest.h>

using pcl_grasp::readEvaluationRecords;
using pcl_grasp_test::TempDir;
using pcl_grasp_test::writeFile;

namespace
{
// Two experiments as pcl_grasp_eval --json writes them (trimmed to the members read).
const std::string kLinear =
    "{\"signature\":\"ours\",\"objects\":\"3 classes\",\"split\":\"cv\",\"views\":\"full\","
    "\"kernel\":\"linear\",\"folds\":4,\"accuracy\":0.9,\"per_class\":{\"bottle\":{\"f1\":1},"
    "\"plate\":{\"f1\":1},\"mug\":{\"f1\":1}},\"confusion\":{\"bottle->bottle\":70,"
    "\"bottle->plate\":1,\"plate->plate\":19,\"mug->mug\":31},\"misclassified\":[]}";
const std::string kRbfOther =
    "{\"signature\":\"ours\",\"objects\":\"3 classes + other\",\"split\":\"cv\",\"views\":"
    "\"partial\",\"kernel\":\"rbf\",\"accuracy\":0.5,\"per_class\":{\"bottle\":{},\"plate\":{},"
    "\"mug\":{}},\"confusion\":{\"bottle->bottle\":3,\"other->unknown\":4,\"other->mug\":2}}";
}  // namespace

TEST(EvaluationRecord, ReadsTheWholeEvalDocument)
{
  TempDir dir;
  writeFile(dir.file("eval.json"), "{\"manifest\":\"m.tsv\",\"objects\":2,\"results\":[\n" +
                                       kLinear + ",\n" + kRbfOther +
                                       "\n],\"real_segments\":[]}\n");
  const auto records = readEvaluationRecords(dir.file("eval.json"));
  ASSERT_EQ(records.size(), 2u);
  const auto& linear = records[0].confusion;
  EXPECT_EQ(linear.truth_labels, (std::vector<std::string>{"bottle", "plate", "mug"}));
  EXPECT_EQ(linear.predicted_labels, linear.truth_labels);
  EXPECT_EQ(linear.counts, (std::vector<std::vector<std::size_t>>{{70, 1, 0}, {0, 19, 0}, {0, 0, 31}}));
  EXPECT_DOUBLE_EQ(linear.accuracy, 0.9);
  EXPECT_EQ(records[0].keys.at("kernel"), "linear");
  EXPECT_EQ(records[0].keys.at("folds"), "4");
  EXPECT_EQ(records[0].describe(), "ours linear cv full, 3 classes");
  // "other" only as a truth, "unknown" only as a prediction.
  const auto& other = records[1].confusion;
  EXPECT_EQ(other.truth_labels, (std::vector<std::string>{"bottle", "plate", "mug", "other"}));
  EXPECT_EQ(other.predicted_labels,
            (std::vector<std::string>{"bottle", "plate", "mug", "unknown"}));
  EXPECT_EQ(other.counts[3][3], 4u);
  EXPECT_EQ(other.counts[3][2], 2u);
}

TEST(EvaluationRecord, ReadsJsonLinesAndSelects)
{
  TempDir dir;
  writeFile(dir.file("eval.jsonl"), kLinear + "\n\n" + kRbfOther + "\n");
  const auto records = readEvaluationRecords(dir.file("eval.jsonl"));
  ASSERT_EQ(records.size(), 2u);
  const auto rbf = pcl_grasp::parseSelection("kernel=rbf,objects=3 classes + other");
  EXPECT_FALSE(records[0].matches(rbf));
  EXPECT_TRUE(records[1].matches(rbf));
  EXPECT_TRUE(records[0].matches(pcl_grasp::parseSelection("")));
  EXPECT_FALSE(records[0].matches(pcl_grasp::parseSelection("colour=blue")));
}

TEST(EvaluationRecord, MalformedJsonNamesTheLine)
{
  TempDir dir;
  writeFile(dir.file("bad.jsonl"), kLinear + "\n{\"signature\": ours}\n");
  try {
    readEvaluationRecords(dir.file("bad.jsonl"));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.file("bad.jsonl") + ":2: malformed JSON"),
              std::string::npos)
        << e.what();
  }
}

TEST(EvaluationRecord, BadFilesAreInputErrors)
{
  TempDir dir;
  EXPECT_THROW(readEvaluationRecords(dir.file("missing.json")), pcl_grasp::InputError);
  writeFile(dir.file("none.json"), "{\"results\":[]}");
  EXPECT_THROW(readEvaluationRecords(dir.file("none.json")), pcl_grasp::InputError);
  writeFile(dir.file("key.json"), "{\"confusion\":{\"bottle\":3}}");
  EXPECT_THROW(readEvaluationRecords(dir.file("key.json")), pcl_grasp::InputError);
  writeFile(dir.file("count.json"), "{\"confusion\":{\"a->b\":\"-3\"}}");
  EXPECT_THROW(readEvaluationRecords(dir.file("count.json")), pcl_grasp::InputError);
}

TEST(EvaluationRecord, DeeplyNestedJsonIsAnInputErrorNotACrash)
{
  TempDir dir;
  writeFile(dir.file("deep.json"), "{\"results\":" + std::string(100000, '[') + "\n");
  try {
    readEvaluationRecords(dir.file("deep.json"));
    FAIL() << "no error";
  }
  catch (const pcl_grasp::InputError& e) {
    EXPECT_EQ(std::string(e.what()), dir.file("deep.json") + ": JSON nested deeper than 64 levels");
  }
}

TEST(EvaluationRecord, SelectionNeedsKeyValuePairs)
{
  EXPECT_EQ(pcl_grasp::parseSelection("a=1,b=x y").size(), 2u);
  EXPECT_EQ(pcl_grasp::parseSelection("a=1,b=x y")[1].second, "x y");
  EXPECT_THROW(pcl_grasp::parseSelection("kernel"), pcl_grasp::ParameterError);
  EXPECT_THROW(pcl_grasp::parseSelection("=rbf"), pcl_grasp::ParameterError);
}
