// A small study (conventions 9.2): ratios in [0, 1], identical with 1 and 2 jobs; the same seed
// gives a byte-identical policy file.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "import/import_map.h"
#include "test_paths.h"
#include "train/policy_json.h"
#include "train/study.h"

namespace sgrl::tools {
namespace {

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Study, SmallStudyIsIndependentOfTheJobCount) {
  Result<ImportedMap> office = importMap(test::sourcePath("samples/office/office.tmj"));
  ASSERT_TRUE(office.ok()) << office.message();
  const Result<Course> course = Course::build(office->grid);
  ASSERT_TRUE(course.ok()) << course.message();
  // The bundled default SA policy (= trainDefaultSaPolicy(0), docs/training-study.md).
  const Result<PolicyFile> saFile = readPolicyJson(test::sourcePath("samples/policies/sa.json"));
  ASSERT_TRUE(saFile.ok()) << saFile.message();
  const Policy* sa = &saFile->policy;

  StudySettings settings;
  settings.trainings = 2;
  settings.oaTraining.sampling.sampleCount = 2000;
  settings.oaTraining.sampling.oa.actionChangePenalty = true;
  settings.jobs = 1;
  const Result<StudyResult> one = runStudy(*course, settings, sa);
  settings.jobs = 2;
  const Result<StudyResult> two = runStudy(*course, settings, sa);
  ASSERT_TRUE(one.ok()) << one.message();
  ASSERT_TRUE(two.ok()) << two.message();
  for (const StudyResult* r : {&*one, &*two}) {
    EXPECT_EQ(r->trainings, 2);
    EXPECT_GE(r->successRatio, 0.0);
    EXPECT_LE(r->successRatio, 1.0);
    EXPECT_GE(r->lowSwitchingRatio, 0.0);
    EXPECT_LE(r->lowSwitchingRatio, r->successRatio);
    EXPECT_GE(r->meanIterations, 1.0);
    EXPECT_LE(r->meanIterations, 20.0);
    EXPECT_FALSE(r->saOnlySuccess);
  }
  EXPECT_EQ(one->successRatio, two->successRatio);
  EXPECT_EQ(one->lowSwitchingRatio, two->lowSwitchingRatio);
  EXPECT_EQ(one->meanIterations, two->meanIterations);
  ASSERT_EQ(one->details.size(), 2u);
  // Recount the ratios from the per-training details.
  int successes = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const StudyTraining& a = one->details[i];
    const StudyTraining& b = two->details[i];
    EXPECT_EQ(a.seed, i);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.run.success, b.run.success);
    EXPECT_EQ(a.run.decisions, b.run.decisions);
    EXPECT_EQ(a.run.actionChanges, b.run.actionChanges);
    successes += a.run.success ? 1 : 0;
  }
  EXPECT_DOUBLE_EQ(one->successRatio, successes / 2.0);
}

TEST(Study, SameSeedGivesAByteIdenticalPolicyFile) {
  const std::string dir = test::scratchDir("train_policy_bytes");
  TrainingSettings settings;
  settings.sampling.sampleCount = 1500;
  TrainingMapChoice choice;  // random map, drawn from the seed
  const auto write = [&](std::uint64_t seed, const std::string& name) {
    const Result<Grid> map = makeTrainingMap(choice, seed);
    EXPECT_TRUE(map.ok());
    const Result<TrainingOutcome> outcome = trainPolicy(*map, choice.describe(), settings, seed);
    EXPECT_TRUE(outcome.ok());
    const std::string path = dir + "/" + name;
    EXPECT_TRUE(writePolicyJson(path, outcome->policy, &outcome->info).ok());
    return readBytes(path);
  };
  const std::string a = write(4, "a.json"), b = write(4, "b.json"), c = write(5, "c.json");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace sgrl::tools
