// A game loop around NavWorld, step by step as docs/tutorial-game-loop.md explains it:
// variable frame times, drawing with the interpolation alpha, syncing only the moved NPCs,
// reacting to events, a door closed by a crate that plans must go around, and an NPC
// called back by teleport. Headless: "drawing" writes a line now and then.
// Usage: game_loop office.nav
#include <cmath>
#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"

namespace {

/// The game's own record of an NPC: its handle and what the renderer shows.
struct Npc {
  sgrl::AgentId id;
  const char* name = "";
  double drawX = 0.0, drawY = 0.0, drawHeading = 0.0;
};

/// Where to draw an agent this frame: between its last two fixed-step poses.
void interpolate(const sgrl::AgentState& s, double alpha, Npc& npc) {
  npc.drawX = s.previousPose.x + alpha * (s.pose.x - s.previousPose.x);
  npc.drawY = s.previousPose.y + alpha * (s.pose.y - s.previousPose.y);
  // Headings wrap at pi: interpolate the short way round.
  const double turn = std::remainder(s.pose.theta - s.previousPose.theta, 2.0 * 3.14159265358979323846);
  npc.drawHeading = s.previousPose.theta + alpha * turn;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s level.nav\n", argv[0]);
    return 2;
  }
  // 1. Load the level once; worlds share it.
  sgrl::Result<sgrl::NavAsset> loaded = sgrl::NavAsset::loadFile(argv[1]);
  if (!loaded) return fail(loaded.message());
  auto level = std::make_shared<const sgrl::NavAsset>(std::move(*loaded));

  // 2. A world: fixed 0.1 s steps, at most 5 per frame, crowd options off.
  sgrl::NavWorldDef worldDef;
  worldDef.maxFixedStepsPerCall = 5;
  sgrl::Result<sgrl::NavWorld> made = sgrl::NavWorld::create(level, worldDef);
  if (!made) return fail(made.message());
  sgrl::NavWorld& world = *made;

  // 3. NPCs: a def per NPC, then a goal each. userData points back to the game's record.
  std::vector<Npc> npcs = {{{}, "guard"}, {{}, "courier"}};
  const sgrl::Vec2 starts[] = {{3.5, 3.5}, {44.5, 24.5}};
  const sgrl::Vec2 goals[] = {{46.5, 46.5}, {5.5, 24.5}};
  for (std::size_t i = 0; i < npcs.size(); ++i) {
    sgrl::AgentDef def;
    def.pose = {starts[i].x, starts[i].y, 0.0};
    def.userData = i;
    sgrl::Result<sgrl::AgentId> id = world.addAgent(def);
    if (!id) return fail(std::string(npcs[i].name) + ": " + id.message());
    npcs[i].id = *id;
    interpolate(*world.agent(*id), 0.0, npcs[i]);  // drawn at its start until it moves
    sgrl::Result<sgrl::GoalPlan> plan = world.setGoal(*id, goals[i]);
    if (!plan) return fail(plan.message());
    std::printf("%s: %s, %zu subgoals, %.1f units\n", npcs[i].name, sgrl::agentStatusName(plan->status),
                plan->subgoalCount, plan->pathLength);
  }

  // 4. The loop. Frame times vary (here a jittery 50-70 Hz); the world runs whole fixed
  // steps and keeps the rest for the next frame.
  std::size_t arrived = 0;
  bool crateDropped = false, calledBack = false;
  for (int frame = 0; frame < 60 * 400 && arrived < npcs.size(); ++frame) {
    const double frameSeconds = 1.0 / (60.0 + 10.0 * std::sin(frame * 0.37));
    sgrl::Result<sgrl::NavStepInfo> stepped = world.step(frameSeconds);
    if (!stepped) return fail(stepped.message());

    // Only the NPCs that moved need their transforms updated.
    for (const sgrl::AgentId id : world.movedAgents())
      for (Npc& npc : npcs)
        if (npc.id == id) interpolate(*world.agent(id), stepped->alpha, npc);

    // Events of this step: valid until the next call that changes the world.
    for (const sgrl::NavEvent& event : world.events()) {
      const Npc& npc = npcs[event.userData];
      switch (event.kind) {
        case sgrl::NavEventKind::GoalReached:
          ++arrived;
          std::printf("t=%6.1f s  %s reached its goal\n", world.simulatedSeconds(), npc.name);
          break;
        case sgrl::NavEventKind::Stuck:
        case sgrl::NavEventKind::PathNotFound:
          std::printf("t=%6.1f s  %s: %s\n", world.simulatedSeconds(), npc.name, sgrl::navEventKindName(event.kind));
          break;
        default: break;  // subgoals, blocked moves, re-plans: a game might animate them
      }
    }

    // At 20 s a crate falls into a doorway. Repair writes it into planning: plans made
    // from now on go around it; NPCs already under way keep theirs and steer round it.
    if (!crateDropped && world.simulatedSeconds() >= 20.0) {
      crateDropped = true;
      sgrl::Result<sgrl::ObstacleId> crate =
          world.addObstacle(sgrl::BoxShape{0.5, 0.5}, {{25.5, 15.5}, 0.3}, sgrl::ObstaclePlanning::Repair);
      std::printf("t=%6.1f s  crate %s\n", world.simulatedSeconds(), crate ? "dropped" : crate.message().c_str());
    }
    // At 30 s the courier is called back to its start: same handle, same goal, new plan.
    if (!calledBack && world.simulatedSeconds() >= 30.0) {
      calledBack = true;
      sgrl::Result<sgrl::AgentStatus> status = world.teleport(npcs[1].id, {starts[1].x, starts[1].y, 3.14});
      std::printf("t=%6.1f s  courier called back: %s\n", world.simulatedSeconds(),
                  status ? sgrl::agentStatusName(*status) : status.message().c_str());
    }
    if (frame % 1200 == 0)
      for (const Npc& npc : npcs)
        std::printf("t=%6.1f s  draw %-7s at (%5.2f, %5.2f) heading %5.2f\n", world.simulatedSeconds(), npc.name,
                    npc.drawX, npc.drawY, npc.drawHeading);
  }
  std::printf("%zu of %zu NPCs arrived after %.1f s\n", arrived, npcs.size(), world.simulatedSeconds());
  return arrived == npcs.size() ? 0 : 1;
}
