// Golden hash: one scene's trajectories pinned bit for bit. The scene touches the parts
// that decide a pose: the office asset baked from the bundled policies, the SA and OA
// policies with the release margin, the sensors seeing the map, other agents and a
// rotated box beside one route (its vertices turned by portableSin/Cos), plans made
// around a box written into planning, and subgoal passing to four goals. No part of it calls the C
// library's transcendental functions (docs/determinism.md), so the hash must hold on any
// x86-64 machine and compiler the project builds with.
//
// When it changes: only for an intended change of behaviour. Say in the commit which
// change moved it and why, and update kGoldenSha256 (the failure message prints the new
// value). A change on another machine alone is a determinism bug, not a new golden value.
#include <map>
#include <string>

#include "bake/sha256.h"
#include "world_test_support.h"

namespace sgrl::test {
namespace {

constexpr const char* kGoldenSha256 = "20c8bd726638d55b28a37b7319cae47080d9efd7308f71c7a8c7b54ec5edc437";

struct GoldenScene {
  std::string bytes;                   ///< events and moved poses of every frame
  std::map<NavEventKind, int> events;  ///< how many of each kind
};

GoldenScene goldenScene() {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  EXPECT_TRUE(asset);
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok()) << made.message();
  NavWorld& world = *made;
  EXPECT_TRUE(world.addObstacle(BoxShape{1.0, 0.6}, {{15.9, 28.0}, 0.6}).ok());
  EXPECT_TRUE(world.addObstacle(BoxShape{1.0, 1.0}, {{36.5, 8.5}, 0.0}, ObstaclePlanning::Repair).ok());
  const Vec2 routes[][2] = {{{3.5, 3.5}, {46.5, 46.5}},
                            {{44.5, 24.5}, {5.5, 24.5}},
                            {{24.5, 5.5}, {24.5, 44.5}},
                            {{31.5, 32.5}, {44.5, 5.5}}};
  std::vector<AgentId> ids;
  for (const auto& route : routes) {
    Result<AgentId> id = world.addAgent(agentAt(route[0].x, route[0].y, 0.25));
    EXPECT_TRUE(id.ok()) << id.message();
    EXPECT_TRUE(world.setGoal(*id, route[1]).ok());
    ids.push_back(*id);
  }
  GoldenScene scene;
  std::string& bytes = scene.bytes;
  const auto append = [&](double value) { bytes.append(reinterpret_cast<const char*>(&value), sizeof value); };
  for (int frame = 0; frame < 300 * 60; ++frame) {  // 300 s at 60 Hz
    EXPECT_TRUE(world.step(1.0 / 60.0).ok());
    for (const NavEvent& e : world.events()) {
      append(static_cast<double>(e.kind) + 0.001 * e.agent.index1);
      ++scene.events[e.kind];
    }
    for (const AgentId id : world.movedAgents()) {
      const AgentState s = stateOf(world, id);
      append(s.pose.x), append(s.pose.y), append(s.pose.theta);
    }
  }
  return scene;
}

TEST(NavWorldGolden, TheSceneHashesToItsGoldenValue) {
  GoldenScene scene = goldenScene();
  EXPECT_EQ(tools::sha256Hex(scene.bytes), kGoldenSha256)
      << "the golden scene's trajectories changed; see this file's header";
  // The scene still exercises what the header says it does.
  EXPECT_EQ(scene.events[NavEventKind::GoalReached], 4) << "every agent of the golden scene arrives";
  EXPECT_GT(scene.events[NavEventKind::SubgoalReached], 4);
}

}  // namespace
}  // namespace sgrl::test
