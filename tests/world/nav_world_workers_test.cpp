// The decision phase on worker threads (NavWorldDef::decisionWorkers) and staggered
// decisions (NavWorldDef::staggerDecisions): a crowd's trajectories and events are the
// same bits for 1 (the sequential loop on the calling thread, no pool), 2 and 4 workers;
// staggering spreads the decisions over the interval without delaying the first one and
// stays independent of frame times.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

/// count agents at seeded free places of the office, each with a goal across it.
std::vector<AgentId> addCrowd(NavWorld& world, int count, std::uint64_t seed) {
  const Grid& planning = world.asset().planningGrid();
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> x(0, planning.width() - 1), y(0, planning.height() - 1);
  const auto freePoint = [&] {
    for (;;) {
      const int cx = x(rng), cy = y(rng);
      if (!planning.blocked(cx, cy)) return planning.cellCenter(cx, cy);
    }
  };
  std::vector<AgentId> ids;
  for (int attempts = 0; static_cast<int>(ids.size()) < count && attempts < 100 * count; ++attempts) {
    const Vec2 start = freePoint();
    Result<AgentId> id = world.addAgent(agentAt(start.x, start.y, 0.0, ids.size()));
    if (!id) continue;  // on another agent: draw again
    Result<GoalPlan> plan = world.setGoal(*id, freePoint());
    if (!plan || plan->status != AgentStatus::Moving) {
      EXPECT_TRUE(world.removeAgent(*id).ok());
      continue;
    }
    ids.push_back(*id);
  }
  EXPECT_EQ(static_cast<int>(ids.size()), count);
  return ids;
}

/// Poses, decision counters and status of every agent, and (withEvents) the step's events.
std::uint64_t crowdHash(const NavWorld& world, const std::vector<AgentId>& ids, bool withEvents = true) {
  Hash64 h;
  for (const AgentId& id : ids) {
    const Result<AgentState> s = world.agent(id);
    if (!s.ok()) continue;
    h.add(s->pose);
    h.add(static_cast<std::uint64_t>(s->action ? 1 + actionIndex(*s->action) : 0));
    h.add(static_cast<std::uint64_t>(s->mdp));
    h.add(static_cast<std::uint64_t>(s->status));
    h.add(static_cast<std::uint64_t>(s->subgoalIndex));
    h.add(static_cast<std::uint64_t>(s->decisions));
    h.add(static_cast<std::uint64_t>(s->actionChanges));
    h.add(static_cast<std::uint64_t>(s->blockedMoves));
  }
  for (const NavEvent& e : withEvents ? world.events() : Span<const NavEvent>()) {
    h.add(static_cast<std::uint64_t>(e.kind));
    h.add(static_cast<std::uint64_t>(e.agent.index1));
    h.add(static_cast<std::uint64_t>(e.subgoalIndex));
    h.add(static_cast<std::uint64_t>(e.kind == NavEventKind::BlockedMove ? static_cast<int>(e.blockedBy) : -1));
  }
  return h.value;
}

struct CrowdRun {
  std::vector<std::uint64_t> hashes;  ///< after each fixed step
  std::size_t decisions = 0;
  std::size_t blockedMoves = 0;
  std::size_t arrivals = 0;
};

/// 200 agents on the office for 30 s (300 fixed steps).
CrowdRun runCrowd(int workers, bool stagger) {
  CrowdRun run;
  NavWorldDef def;
  def.decisionWorkers = workers;
  def.staggerDecisions = stagger;
  Result<NavWorld> made = NavWorld::create(officeAsset(), def);
  EXPECT_TRUE(made.ok()) << made.message();
  if (!made.ok()) return run;
  NavWorld& world = *made;
  const std::vector<AgentId> ids = addCrowd(world, 200, 11);
  for (int k = 0; k < 300; ++k) {
    stepOnce(world);
    for (const NavEvent& e : world.events()) {
      if (e.kind == NavEventKind::BlockedMove) ++run.blockedMoves;
      if (e.kind == NavEventKind::GoalReached) ++run.arrivals;
    }
    run.hashes.push_back(crowdHash(world, ids));
  }
  for (const AgentId& id : ids) run.decisions += stateOf(world, id).decisions;
  return run;
}

void expectSameRun(const CrowdRun& reference, const CrowdRun& other, const char* name) {
  SCOPED_TRACE(name);
  ASSERT_EQ(other.hashes.size(), reference.hashes.size());
  for (std::size_t k = 0; k < reference.hashes.size(); ++k)
    ASSERT_EQ(other.hashes[k], reference.hashes[k]) << "the crowd differs after fixed step " << k + 1;
  EXPECT_EQ(other.decisions, reference.decisions);
  EXPECT_EQ(other.blockedMoves, reference.blockedMoves);
}

TEST(NavWorldWorkers, ACrowdsTrajectoriesAreTheSameBitsForOneTwoAndFourWorkers) {
  ASSERT_NE(officeAsset(), nullptr);
  for (const bool stagger : {false, true}) {
    SCOPED_TRACE(stagger ? "staggered" : "not staggered");
    const CrowdRun sequential = runCrowd(1, stagger);
    // The run is worth comparing: the agents decided often, bumped into each other and arrived.
    ASSERT_EQ(sequential.hashes.size(), 300u);
    EXPECT_GT(sequential.decisions, 200u * 300u / 5u / 2u);
    EXPECT_GT(sequential.blockedMoves, 0u);
    EXPECT_GT(sequential.arrivals, 0u);
    std::vector<std::uint64_t> distinct = sequential.hashes;
    std::sort(distinct.begin(), distinct.end());
    EXPECT_EQ(std::unique(distinct.begin(), distinct.end()), distinct.end());
    expectSameRun(sequential, runCrowd(2, stagger), "2 workers");
    expectSameRun(sequential, runCrowd(4, stagger), "4 workers");
  }
}

TEST(NavWorldWorkers, TheWorkerCountIsCheckedAndAWorldWithWorkersStaysMovable) {
  for (const int bad : {0, -1, NavWorldDef::kMaxDecisionWorkers + 1}) {
    NavWorldDef def;
    def.decisionWorkers = bad;
    const Status s = def.validate();
    ASSERT_FALSE(s.ok()) << bad;
    EXPECT_TRUE(contains(s.message(), "decisionWorkers")) << s.message();
    EXPECT_TRUE(contains(s.message(), std::to_string(bad))) << s.message();
    EXPECT_FALSE(NavWorld::create(officeAsset(), def).ok());
  }
  NavWorldDef def;
  def.decisionWorkers = 3;
  Result<NavWorld> made = NavWorld::create(officeAsset(), def);
  ASSERT_TRUE(made.ok()) << made.message();
  const std::vector<AgentId> ids = addCrowd(*made, 60, 5);
  NavWorld moved = std::move(*made);  // the pool goes with the world's state
  for (int k = 0; k < 20; ++k) stepOnce(moved);
  NavWorld assigned = std::move(moved);
  for (int k = 0; k < 20; ++k) stepOnce(assigned);
  EXPECT_NEAR(assigned.simulatedSeconds(), 4.0, 1e-9);
  EXPECT_GT(stateOf(assigned, ids.front()).decisions, 1u);
}

/// Per agent (by slot), the fixed steps (1-based) in which it decided, and the steps in
/// which its move was blocked.
struct DecisionLog {
  std::map<std::uint32_t, std::vector<int>> decided;
  std::map<std::uint32_t, std::set<int>> blocked;
  std::vector<int> blockedPerStep;  ///< [k - 1]: blocked moves in step k
};

DecisionLog logDecisions(bool stagger, int agents, int steps) {
  NavWorldDef def;
  def.staggerDecisions = stagger;
  Result<NavWorld> made = NavWorld::create(officeAsset(), def);
  EXPECT_TRUE(made.ok());
  DecisionLog log;
  if (!made.ok()) return log;
  NavWorld& world = *made;
  const std::vector<AgentId> ids = addCrowd(world, agents, 23);
  std::map<std::uint32_t, std::size_t> before;
  for (int k = 1; k <= steps; ++k) {
    stepOnce(world);
    int blocked = 0;
    for (const NavEvent& e : world.events())
      if (e.kind == NavEventKind::BlockedMove) {
        ++blocked;
        log.blocked[e.agent.index1 - 1].insert(k);
      }
    log.blockedPerStep.push_back(blocked);
    for (const AgentId& id : ids) {
      const std::size_t now = stateOf(world, id).decisions;
      if (now != before[id.index1]) log.decided[id.index1 - 1].push_back(k);
      before[id.index1] = now;
    }
  }
  return log;
}

TEST(NavWorldStagger, DecisionsAreSpreadOverTheIntervalAndTheFirstIsNotDelayed) {
  ASSERT_NE(officeAsset(), nullptr);
  const int agents = 100, steps = 60, interval = 5;
  for (const bool stagger : {false, true}) {
    SCOPED_TRACE(stagger ? "staggered" : "not staggered");
    const DecisionLog log = logDecisions(stagger, agents, steps);
    ASSERT_EQ(static_cast<int>(log.decided.size()), agents);
    std::vector<int> perStep(static_cast<std::size_t>(steps) + 1, 0);
    for (const auto& [slot, at] : log.decided) {
      ASSERT_FALSE(at.empty());
      EXPECT_EQ(at.front(), 1) << "slot " << slot << ": the first decision comes with the first step";
      const auto blockedAt = log.blocked.find(slot);
      for (std::size_t i = 1; i < at.size(); ++i) {
        // Never an action held longer than the interval.
        EXPECT_LE(at[i] - at[i - 1], interval) << "slot " << slot;
        const bool afterBlock = blockedAt != log.blocked.end() && blockedAt->second.count(at[i] - 1) > 0;
        if (afterBlock) continue;  // decides again at once, in both modes
        if (stagger) {
          // On the slot's phase: fixed step number (0-based) = slot index mod interval.
          EXPECT_EQ((at[i] - 1) % interval, static_cast<int>(slot % interval)) << "slot " << slot << " step " << at[i];
        } else {
          EXPECT_EQ(at[i] - at[i - 1], interval) << "slot " << slot;
        }
      }
      for (int k : at) ++perStep[static_cast<std::size_t>(k)];
    }
    EXPECT_EQ(perStep[1], agents);
    // Later steps: without staggering everyone decides again in steps 6, 11, ...;
    // staggered, a step holds the agents of its phase plus those blocked just before.
    int most = 0;
    for (int k = 2; k <= steps; ++k) {
      const int beyondBlocked =
          perStep[static_cast<std::size_t>(k)] - log.blockedPerStep[static_cast<std::size_t>(k) - 2];
      most = std::max(most, beyondBlocked);
      if (stagger) {
        EXPECT_LE(beyondBlocked, agents / interval) << "step " << k;
      }
    }
    if (stagger) {
      EXPECT_GE(most, agents / interval / 2);
    } else {
      EXPECT_GT(most, agents / 2);
    }
  }
}

TEST(NavWorldStagger, StaggeredDecisionsDoNotDependOnFrameTimes) {
  ASSERT_NE(officeAsset(), nullptr);
  const int steps = 100;
  std::map<int, std::uint64_t> byStep[2];
  const double frames[2] = {0.1, 1.0 / 60.0};
  for (int run = 0; run < 2; ++run) {
    NavWorldDef def;
    def.staggerDecisions = true;
    def.decisionWorkers = run + 1;
    Result<NavWorld> made = NavWorld::create(officeAsset(), def);
    ASSERT_TRUE(made.ok());
    NavWorld& world = *made;
    const std::vector<AgentId> ids = addCrowd(world, 80, 31);
    int fixedSteps = 0;
    while (fixedSteps < steps) {
      Result<NavStepInfo> info = world.step(frames[run]);
      ASSERT_TRUE(info.ok());
      fixedSteps += info->fixedSteps;
      // Not the events: a frame without a fixed step still hands out setGoal's.
      if (info->fixedSteps > 0) byStep[run][fixedSteps] = crowdHash(world, ids, false);
    }
  }
  int compared = 0;
  for (const auto& [step, hash] : byStep[1]) {
    const auto it = byStep[0].find(step);
    if (it == byStep[0].end()) continue;
    ++compared;
    ASSERT_EQ(hash, it->second) << "after " << step << " fixed steps";
  }
  EXPECT_GE(compared, steps - 1);
}

}  // namespace
}  // namespace sgrl::test
