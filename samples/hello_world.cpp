// Hello world of sgrl: the whole host set-up of a game that moves one NPC.
//   1. load a baked level (sgrl bake samples/office/office.tmj -o office.nav);
//   2. make a world on it, add an agent, give it a goal;
//   3. step the world every frame and read the agent's pose and the events.
// Usage: hello_world office.nav
#include <cstdio>
#include <memory>
#include <utility>

#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s level.nav\n", argv[0]);
    return 2;
  }
  sgrl::Result<sgrl::NavAsset> loaded = sgrl::NavAsset::loadFile(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "error: %s\n", loaded.message().c_str());
    return 1;
  }
  auto asset = std::make_shared<const sgrl::NavAsset>(std::move(*loaded));

  sgrl::Result<sgrl::NavWorld> world = sgrl::NavWorld::create(asset);  // NavWorldDef defaults: 0.1 s steps
  if (!world) {
    std::fprintf(stderr, "error: %s\n", world.message().c_str());
    return 1;
  }

  sgrl::AgentDef npc;
  npc.pose = {3.5, 3.5, 0.0};  // world units, heading in radians
  sgrl::Result<sgrl::AgentId> agent = world->addAgent(npc);
  if (!agent) {
    std::fprintf(stderr, "error: %s\n", agent.message().c_str());
    return 1;
  }
  sgrl::Result<sgrl::GoalPlan> plan = world->setGoal(*agent, {46.5, 46.5});
  if (!plan || plan->status != sgrl::AgentStatus::Moving) {
    std::fprintf(stderr, "error: no path to the goal\n");
    return 1;
  }
  std::printf("planned %zu subgoals, %.2f units\n", plan->subgoalCount, plan->pathLength);

  const double frame = 1.0 / 60.0;  // the game's frame time; any value works
  for (int frameIndex = 0; frameIndex < 60 * 300; ++frameIndex) {
    if (!world->step(frame)) return 1;
    for (const sgrl::NavEvent& event : world->events())
      if (event.kind != sgrl::NavEventKind::BlockedMove)
        std::printf("t=%6.1f s  %s %zu\n", world->simulatedSeconds(), sgrl::navEventKindName(event.kind),
                    event.subgoalIndex);
    const sgrl::AgentState state = *world->agent(*agent);
    if (frameIndex % 300 == 0)
      std::printf("t=%6.1f s  pose (%.2f, %.2f, %.2f)  %s\n", world->simulatedSeconds(), state.pose.x, state.pose.y,
                  state.pose.theta, sgrl::agentStatusName(state.status));
    if (state.status == sgrl::AgentStatus::Arrived) {
      std::printf("arrived after %.1f s, %zu decisions, %zu blocked moves\n", world->simulatedSeconds(),
                  state.decisions, state.blockedMoves);
      return 0;
    }
  }
  std::fprintf(stderr, "error: the agent did not arrive in 300 s\n");
  return 1;
}
