// The world behind `sgrl serve` (editor_tools/serve/world_session.h), without HTTP: NPCs,
// goals and boxes by viewer id, the caps, what a bad request leaves unchanged, stepping
// in real time at the chosen speed, and the state the page polls.
#include <gtest/gtest.h>

#include <cmath>

#include "../world/world_test_support.h"
#include "serve/world_session.h"

namespace sgrl::serve {
namespace {

Result<WorldSession> officeSession(int maxAgents = 5, int maxObstacles = 2) {
  SessionSettings settings;
  settings.maxAgents = maxAgents;
  settings.maxObstacles = maxObstacles;
  settings.levelName = "office";
  int draws = 0;
  settings.drawRoute = [draws]() mutable -> Result<RandomRoute> {
    ++draws;
    return RandomRoute{{3.5 + 3.0 * (draws % 4), 3.5}, {46.5, 46.5}};
  };
  return WorldSession::create(test::officeAsset(), std::move(settings));
}

TEST(WorldSession, AnNpcPlacedAndGivenAGoalDrivesThereInRealTimeAtTheChosenSpeed) {
  Result<WorldSession> session = officeSession();
  ASSERT_TRUE(session.ok()) << session.message();
  Result<nlohmann::json> added = session->addAgent({{"x", 3.5}, {"y", 3.5}});
  ASSERT_TRUE(added.ok()) << added.message();
  const std::int64_t id = (*added)["id"].get<std::int64_t>();
  Result<nlohmann::json> goal = session->setGoal({{"id", id}, {"x", 46.5}, {"y", 46.5}});
  ASSERT_TRUE(goal.ok()) << goal.message();
  EXPECT_EQ((*goal)["status"], "moving");
  ASSERT_TRUE(session->control({{"speed", 4.0}}).ok());
  // 1 s of wall time at 4x: 40 fixed steps of 0.1 s.
  for (int i = 0; i < 100; ++i) ASSERT_TRUE(session->advance(0.01).ok());
  nlohmann::json state = session->state(0, id);
  EXPECT_NEAR(state["t"].get<double>(), 4.0, 1e-9);
  ASSERT_EQ(state["agents"].size(), 1u);
  // The plan and the trail come once; a poll at the latest revision gets neither again.
  EXPECT_TRUE(state["plans"].contains(std::to_string(id)));
  EXPECT_TRUE(state["trails"].contains(std::to_string(id)));
  const nlohmann::json again = session->state(state["rev"].get<std::uint64_t>(), 0);
  EXPECT_TRUE(again["plans"].empty());
  EXPECT_TRUE(again["trails"].empty());
  EXPECT_FALSE(again.contains("selected"));
  // The selected NPC's details: six readings within the range, the path driven so far
  // equal to the trail's length (to its 0.05 spacing), the SSG length of its plan.
  const nlohmann::json& details = state["selected"];
  ASSERT_EQ(details["rays"].size(), 6u);
  for (const auto& ray : details["rays"]) {
    EXPECT_GE(ray[1].get<double>(), 0.0);
    EXPECT_LE(ray[1].get<double>(), details["sensorRange"].get<double>());
  }
  EXPECT_EQ(details["ssgLength"].get<double>(), (*goal)["pathLength"].get<double>());
  const std::vector<double> trail = state["trails"][std::to_string(id)].get<std::vector<double>>();
  double trailLength = 0.0;
  for (std::size_t i = 2; i + 1 < trail.size(); i += 2)
    trailLength += std::hypot(trail[i] - trail[i - 2], trail[i + 1] - trail[i - 1]);
  EXPECT_GT(details["travelled"].get<double>(), 0.5);
  EXPECT_NEAR(details["travelled"].get<double>(), trailLength, 0.06);
  // Paused: no time passes.
  ASSERT_TRUE(session->control({{"playing", false}}).ok());
  ASSERT_TRUE(session->advance(1.0).ok());
  EXPECT_NEAR(session->state(0, 0)["t"].get<double>(), 4.0, 1e-9);
  ASSERT_TRUE(session->control({{"step", true}}).ok());
  EXPECT_NEAR(session->state(0, 0)["t"].get<double>(), 4.1, 1e-9);
}

TEST(WorldSession, UnknownIdsAndBadValuesAreRefusedAndChangeNothing) {
  Result<WorldSession> session = officeSession();
  ASSERT_TRUE(session.ok()) << session.message();
  const std::int64_t id = (*session->addAgent({{"x", 3.5}, {"y", 3.5}}))["id"].get<std::int64_t>();
  const Result<nlohmann::json> unknown = session->setGoal({{"id", id + 100}, {"x", 10.0}, {"y", 10.0}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.code(), ErrorCode::StaleHandle);  // the server answers 404
  EXPECT_FALSE(session->setGoal({{"id", id}, {"x", 100.0}, {"y", 10.0}}).ok());
  EXPECT_FALSE(session->addAgent({{"x", 3.5}, {"y", 3.5}}).ok());  // on the first NPC
  EXPECT_FALSE(session->control({{"speed", 9.0}, {"playing", false}}).ok());
  const nlohmann::json state = session->state(0, 0);
  EXPECT_TRUE(state["playing"].get<bool>()) << "a refused control request changed the world";
  EXPECT_EQ(state["speed"].get<double>(), 1.0);
  ASSERT_TRUE(session->removeAgent({{"id", id}}).ok());
  EXPECT_EQ(session->removeAgent({{"id", id}}).code(), ErrorCode::StaleHandle);
  EXPECT_TRUE(session->state(0, 0)["agents"].empty());
}

TEST(WorldSession, TheCapsOnNpcsAndBoxesAnswerWithTheOptionToChange) {
  Result<WorldSession> session = officeSession(/*maxAgents=*/3, /*maxObstacles=*/1);
  ASSERT_TRUE(session.ok()) << session.message();
  Result<nlohmann::json> spawned = session->spawn({{"count", 3}});
  ASSERT_TRUE(spawned.ok()) << spawned.message();
  EXPECT_EQ((*spawned)["added"], 3);
  const Result<nlohmann::json> more = session->addAgent({{"x", 20.5}, {"y", 3.5}});
  ASSERT_FALSE(more.ok());
  EXPECT_NE(more.message().find("--max-agents 3"), std::string::npos) << more.message();
  EXPECT_FALSE(session->spawn({{"count", 1}}).ok());
  ASSERT_TRUE(session->addBox({{"x", 25.0}, {"y", 40.0}, {"w", 1.0}, {"h", 1.0}}).ok());
  const Result<nlohmann::json> second = session->addBox({{"x", 30.0}, {"y", 40.0}, {"w", 1.0}, {"h", 1.0}});
  ASSERT_FALSE(second.ok());
  EXPECT_NE(second.message().find("--max-obstacles 1"), std::string::npos) << second.message();
  const nlohmann::json state = session->state(0, 0);
  EXPECT_EQ(state["agents"].size(), 3u);
  EXPECT_EQ(state["obstacles"].size(), 1u);
}

TEST(WorldSession, ARepairedBoxBlocksItsCellsForPlanningUntilRemoved) {
  Result<WorldSession> session = officeSession();
  ASSERT_TRUE(session.ok()) << session.message();
  const std::string before = session->level()["cells"].get<std::string>();
  Result<nlohmann::json> box = session->addBox({{"x", 25.0}, {"y", 40.0}, {"w", 2.0}, {"h", 2.0}});
  ASSERT_TRUE(box.ok()) << box.message();
  const std::string with = session->level()["cells"].get<std::string>();
  EXPECT_NE(with, before);
  ASSERT_TRUE(session->removeBox({{"id", (*box)["id"]}}).ok());
  EXPECT_EQ(session->level()["cells"].get<std::string>(), before);
}

TEST(WorldSession, ARecordingHoldsOneFramePerFixedStep) {
  Result<WorldSession> session = officeSession();
  ASSERT_TRUE(session.ok()) << session.message();
  EXPECT_FALSE(session->replay().ok());
  const std::int64_t id = (*session->addAgent({{"x", 3.5}, {"y", 3.5}}))["id"].get<std::int64_t>();
  ASSERT_TRUE(session->setGoal({{"id", id}, {"x", 46.5}, {"y", 46.5}}).ok());
  ASSERT_TRUE(session->record({{"on", true}}).ok());
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(session->advance(0.1).ok());
  ASSERT_TRUE(session->record({{"on", false}}).ok());
  Result<nlohmann::json> replay = session->replay();
  ASSERT_TRUE(replay.ok()) << replay.message();
  const nlohmann::json& frames = (*replay)["frames"];
  ASSERT_EQ(frames.size(), 11u);  // the frame at the start, then one per step
  EXPECT_TRUE(frames[0].contains("p"));
  for (std::size_t k = 1; k < frames.size(); ++k)
    EXPECT_NEAR(frames[k]["t"].get<double>() - frames[k - 1]["t"].get<double>(), 0.1, 1e-9);
}

}  // namespace
}  // namespace sgrl::serve
