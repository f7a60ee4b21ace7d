// Stepping: frame-time independence (60 Hz, 144 Hz, jittery and long frames give the
// same trajectories bit for bit), maxFixedStepsPerCall and droppedSeconds, alpha, bad
// frame times, and determinism across worlds (same calls, same bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "world_test_support.h"

namespace sgrl::test {
namespace {

/// Five NPCs crossing the office through the corridors, two obstacles in their way.
std::vector<AgentId> setUpOfficeScene(NavWorld& world) {
  std::vector<AgentId> ids;
  EXPECT_TRUE(world.addObstacle(BoxShape{0.5, 0.5}, {{15.5, 25.5}, 0.0}).ok());
  EXPECT_TRUE(world.addObstacle(CircleShape{0.5}, {{24.5, 12.5}, 0.0}).ok());
  const Vec2 from[] = {{3.5, 3.5}, {5.5, 25.5}, {44.5, 24.5}, {24.5, 5.5}, {31.5, 32.5}};
  const Vec2 to[] = {{46.5, 46.5}, {44.5, 25.5}, {5.5, 24.5}, {24.5, 44.5}, {16.5, 18.5}};
  for (std::size_t i = 0; i < 5; ++i) {
    Result<AgentId> id = world.addAgent(agentAt(from[i].x, from[i].y, 0.5 * static_cast<double>(i), 10 + i));
    EXPECT_TRUE(id.ok()) << id.message();
    if (!id.ok()) continue;
    Result<GoalPlan> plan = world.setGoal(*id, to[i]);
    EXPECT_TRUE(plan.ok() && plan->status == AgentStatus::Moving);
    ids.push_back(*id);
  }
  return ids;
}

struct EventRecord {
  NavEventKind kind;
  std::uint32_t agent;
  std::size_t subgoalIndex;
  BodyKind blockedBy;
  std::uint64_t userData;
  friend bool operator==(const EventRecord& a, const EventRecord& b) {
    return a.kind == b.kind && a.agent == b.agent && a.subgoalIndex == b.subgoalIndex &&
           (a.kind != NavEventKind::BlockedMove || a.blockedBy == b.blockedBy) && a.userData == b.userData;
  }
};

struct Trace {
  std::map<int, std::uint64_t> hashAtStep;  ///< poses of all agents after that many fixed steps
  std::vector<RobotPose> finalPoses;
  std::vector<EventRecord> events;
  int fixedSteps = 0;
  int calls = 0;
};

std::uint64_t poseHash(const NavWorld& world, const std::vector<AgentId>& ids) {
  Hash64 h;
  for (const AgentId& id : ids) {
    const Result<AgentState> s = world.agent(id);
    if (s.ok()) h.add(s->pose);
  }
  return h.value;
}

/// Steps the office scene with frames from nextFrame until exactly totalSteps fixed steps
/// have run (near the end frames are cut to one fixed step, so that no call overshoots).
Trace runWithFrames(const std::shared_ptr<const NavAsset>& asset, const std::function<double()>& nextFrame,
                    int totalSteps) {
  Trace trace;
  Result<NavWorld> made = NavWorld::create(asset);
  EXPECT_TRUE(made.ok());
  if (!made.ok()) return trace;
  NavWorld& world = *made;
  const std::vector<AgentId> ids = setUpOfficeScene(world);
  while (trace.fixedSteps < totalSteps) {
    double frame = nextFrame();
    if (totalSteps - trace.fixedSteps <= world.def().maxFixedStepsPerCall) frame = std::min(frame, 0.1);
    Result<NavStepInfo> info = world.step(frame);
    EXPECT_TRUE(info.ok());
    if (!info.ok()) return trace;
    ++trace.calls;
    EXPECT_EQ(info->droppedSeconds, 0.0) << "frame " << frame;
    EXPECT_GE(info->alpha, 0.0);
    EXPECT_LT(info->alpha, 1.0);
    trace.fixedSteps += info->fixedSteps;
    for (const NavEvent& e : world.events())
      trace.events.push_back({e.kind, e.agent.index1, e.subgoalIndex, e.blockedBy, e.userData});
    if (info->fixedSteps > 0) trace.hashAtStep[trace.fixedSteps] = poseHash(world, ids);
  }
  EXPECT_NEAR(world.simulatedSeconds(), totalSteps * world.def().fixedStepSeconds, 1e-9);
  for (const AgentId& id : ids) trace.finalPoses.push_back(stateOf(world, id).pose);
  return trace;
}

void expectSameTrace(const Trace& reference, const Trace& other, const char* name) {
  SCOPED_TRACE(name);
  ASSERT_EQ(other.fixedSteps, reference.fixedSteps);
  ASSERT_EQ(other.finalPoses.size(), reference.finalPoses.size());
  for (std::size_t i = 0; i < reference.finalPoses.size(); ++i)
    EXPECT_TRUE(sameBits(other.finalPoses[i], reference.finalPoses[i]))
        << "agent " << i << ": " << str(other.finalPoses[i]) << " vs " << str(reference.finalPoses[i]);
  int compared = 0;
  for (const auto& [step, hash] : other.hashAtStep) {
    const auto it = reference.hashAtStep.find(step);
    if (it == reference.hashAtStep.end()) continue;
    ++compared;
    if (hash != it->second) {
      ADD_FAILURE() << "poses differ after " << step << " fixed steps";
      break;
    }
  }
  EXPECT_GT(compared, reference.fixedSteps / 10);
  EXPECT_TRUE(other.events == reference.events)
      << other.events.size() << " events vs " << reference.events.size() << " in the reference";
}

TEST(NavWorldStepping, FrameTimesDoNotChangeTrajectories) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  const int steps = 250;  // 25 s
  const Trace reference = runWithFrames(
      asset, [] { return 0.1; }, steps);
  ASSERT_EQ(reference.fixedSteps, steps);
  ASSERT_EQ(reference.calls, steps);
  ASSERT_FALSE(reference.events.empty());
  // Sanity: the agents did move.
  ASSERT_FALSE(sameBits(reference.finalPoses[0], RobotPose{3.5, 3.5, 0.0}));

  const Trace hz60 = runWithFrames(
      asset, [] { return 1.0 / 60.0; }, steps);
  expectSameTrace(reference, hz60, "60 Hz");
  EXPECT_GT(hz60.calls, 5 * steps);
  const Trace hz144 = runWithFrames(
      asset, [] { return 1.0 / 144.0; }, steps);
  expectSameTrace(reference, hz144, "144 Hz");
  const Trace long5 = runWithFrames(
      asset, [] { return 0.5; }, steps);  // five fixed steps a call
  expectSameTrace(reference, long5, "0.5 s frames");
  std::mt19937_64 random(20240611);
  std::uniform_real_distribution<double> uniform(0.0, 0.45);  // up to 5 fixed steps: nothing dropped
  const Trace jitter = runWithFrames(
      asset,
      [&] {
        const double roll = uniform(random);
        if (roll < 0.03) return 0.0;   // empty frames
        if (roll < 0.06) return 1e-6;  // tiny ones
        return uniform(random);
      },
      steps);
  expectSameTrace(reference, jitter, "jittery frames");
}

TEST(NavWorldStepping, AHugeFrameRunsAtMostMaxFixedStepsAndReportsTheRestAsDropped) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  struct Case {
    int maxSteps;
    double frame;
  };
  for (const Case c : {Case{5, 10.0}, Case{5, 0.5}, Case{2, 1.05}, Case{1, 0.25}, Case{3, 0.37}}) {
    SCOPED_TRACE(::testing::Message() << "max " << c.maxSteps << ", frame " << c.frame);
    NavWorldDef def;
    def.maxFixedStepsPerCall = c.maxSteps;
    SGRL_MAKE_WORLD(world, asset, def);
    SGRL_MAKE_WORLD(reference, asset, def);
    const AgentId id = world.addAgent(agentAt(3.5, 3.5)).value();
    const AgentId refId = reference.addAgent(agentAt(3.5, 3.5)).value();
    ASSERT_TRUE(world.setGoal(id, {46.5, 46.5}).ok());
    ASSERT_TRUE(reference.setGoal(refId, {46.5, 46.5}).ok());
    Result<NavStepInfo> info = world.step(c.frame);
    ASSERT_TRUE(info.ok()) << info.message();
    const int expectedSteps = std::min(c.maxSteps, static_cast<int>(std::floor(c.frame / 0.1 + 1e-9)));
    EXPECT_EQ(info->fixedSteps, expectedSteps);
    EXPECT_GE(info->alpha, 0.0);
    EXPECT_LT(info->alpha, 1.0);
    EXPECT_GE(info->droppedSeconds, 0.0);
    // Every second of the frame is run, kept for the next call (alpha) or dropped.
    EXPECT_NEAR(info->droppedSeconds + info->fixedSteps * 0.1 + info->alpha * 0.1, c.frame, 1e-9);
    if (c.frame / 0.1 >= c.maxSteps + 1) {
      EXPECT_GT(info->droppedSeconds, 0.0);
    }
    if (c.frame <= c.maxSteps * 0.1 + 1e-12) {
      EXPECT_EQ(info->droppedSeconds, 0.0);
    }
    EXPECT_NEAR(world.simulatedSeconds(), expectedSteps * 0.1, 1e-12);
    // The long frame is the same as that many single steps, not one long move.
    for (int i = 0; i < expectedSteps; ++i) stepOnce(reference);
    EXPECT_TRUE(sameBits(stateOf(world, id).pose, stateOf(reference, refId).pose))
        << str(stateOf(world, id).pose) << " vs " << str(stateOf(reference, refId).pose);
  }
}

TEST(NavWorldStepping, AlphaIsTheFractionOfAFixedStepLeftOver) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const AgentId id = world.addAgent(agentAt(3.5, 3.5)).value();
  ASSERT_TRUE(world.setGoal(id, {46.5, 46.5}).ok());

  Result<NavStepInfo> a = world.step(0.04);
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a->fixedSteps, 0);
  EXPECT_NEAR(a->alpha, 0.4, 1e-9);
  EXPECT_EQ(world.simulatedSeconds(), 0.0);
  EXPECT_TRUE(copyMoved(world).empty());
  EXPECT_TRUE(sameBits(stateOf(world, id).pose, RobotPose{3.5, 3.5, 0.0}));
  Result<NavStepInfo> b = world.step(0.08);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->fixedSteps, 1);
  EXPECT_NEAR(b->alpha, 0.2, 1e-9);
  Result<NavStepInfo> c = world.step(0.0);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->fixedSteps, 0);
  EXPECT_NEAR(c->alpha, 0.2, 1e-9);
  EXPECT_TRUE(copyMoved(world).empty());
  // 0.04 + 0.08 + 0.08 = 0.2 s exactly in whole nanoseconds; an accumulator of doubles
  // (0.04 + 0.08 - 0.1 + 0.08 = 0.09999999999999999) would be one step short.
  Result<NavStepInfo> d = world.step(0.08);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->fixedSteps, 1);
  EXPECT_NEAR(d->alpha, 0.0, 1e-9);
  EXPECT_NEAR(world.simulatedSeconds(), 0.2, 1e-12);

  // Over random frames: steps and alpha follow the running total.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 0.12);
  long long totalNs = 200000000;
  long long steps = 2;
  for (int i = 0; i < 300; ++i) {
    const long long ns = static_cast<long long>(uniform(random) * 1e9);  // whole nanoseconds
    totalNs += ns;
    Result<NavStepInfo> info = world.step(static_cast<double>(ns) * 1e-9);
    ASSERT_TRUE(info.ok());
    steps += info->fixedSteps;
    const long long leftNs = totalNs - steps * 100000000LL;
    // Seconds to nanoseconds may round or truncate: allow 1 ns per frame of drift.
    ASSERT_GE(leftNs, -1000) << "frame " << i;
    ASSERT_LT(leftNs, 100001000LL) << "frame " << i;
    EXPECT_NEAR(info->alpha, static_cast<double>(std::clamp(leftNs, 0LL, 99999999LL)) / 1e8, 1e-5) << "frame " << i;
    EXPECT_GE(info->alpha, 0.0);
    EXPECT_LT(info->alpha, 1.0);
  }
  EXPECT_NEAR(world.simulatedSeconds(), static_cast<double>(steps) * 0.1, 1e-9);
}

TEST(NavWorldStepping, RefusesFrameTimesThatAreNegativeOrNotFinite) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  SGRL_MAKE_WORLD(world, asset);
  const AgentId id = world.addAgent(agentAt(3.5, 3.5)).value();
  ASSERT_TRUE(world.setGoal(id, {46.5, 46.5}).ok());
  stepOnce(world);
  const RobotPose pose = stateOf(world, id).pose;
  for (double frame : {-0.1, -1e-9, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
    Result<NavStepInfo> info = world.step(frame);
    ASSERT_FALSE(info.ok()) << frame;
    EXPECT_EQ(info.code(), ErrorCode::BadArgument);
    EXPECT_NEAR(world.simulatedSeconds(), 0.1, 1e-12);
    EXPECT_TRUE(sameBits(stateOf(world, id).pose, pose));
  }
  // And the world goes on normally.
  stepOnce(world);
  EXPECT_NEAR(world.simulatedSeconds(), 0.2, 1e-12);
}

// --------------------------------------------------------------------- determinism

/// A scripted run: the office scene, three more agents, and changes along the way.
struct ScriptedRun {
  NavWorld world;
  std::vector<AgentId> ids;
  ObstacleId late{};
};

void scriptStep(ScriptedRun& run, int k) {
  NavWorld& w = run.world;
  switch (k) {
    case 0: {
      run.ids = setUpOfficeScene(w);
      const Vec2 from[] = {{45.5, 45.5}, {5.5, 35.5}, {32.5, 17.5}};
      const Vec2 to[] = {{4.5, 4.5}, {44.5, 17.5}, {15.5, 44.5}};
      for (std::size_t i = 0; i < 3; ++i) {
        Result<AgentId> id = w.addAgent(agentAt(from[i].x, from[i].y, -1.0, 50 + i));
        EXPECT_TRUE(id.ok());
        if (!id.ok()) continue;
        EXPECT_TRUE(w.setGoal(*id, to[i]).ok());
        run.ids.push_back(*id);
      }
      break;
    }
    case 50: {
      Result<ObstacleId> o = w.addObstacle(BoxShape{0.6, 0.4}, {{35.5, 17.5}, 0.4});
      EXPECT_TRUE(o.ok());
      if (o.ok()) run.late = *o;
      break;
    }
    case 100: EXPECT_TRUE(w.teleport(run.ids[0], {16.5, 4.5, 0.5}).ok()); break;
    case 150: EXPECT_TRUE(w.setGoal(run.ids[1], {5.5, 44.5}).ok()); break;
    case 200: EXPECT_TRUE(w.removeAgent(run.ids[2]).ok()); break;
    case 210: {
      Result<AgentId> id = w.addAgent(agentAt(44.5, 5.5, 2.0, 99));
      EXPECT_TRUE(id.ok());
      if (id.ok()) {
        EXPECT_TRUE(w.setGoal(*id, {31.5, 45.5}).ok());
        run.ids.push_back(*id);
      }
      break;
    }
    case 250: EXPECT_TRUE(w.moveObstacle(run.late, {{36.5, 18.5}, -0.2}).ok()); break;
    case 260: EXPECT_TRUE(w.clearGoal(run.ids[3]).ok()); break;
    default: break;
  }
}

/// Everything observable after a step: every live agent's state and the step's events.
std::uint64_t stateHash(const ScriptedRun& run) {
  Hash64 h;
  for (const AgentId& id : run.ids) {
    const Result<AgentState> s = run.world.agent(id);
    if (!s.ok()) continue;
    h.add(s->pose);
    h.add(s->previousPose);
    h.add(s->velocity.linear);
    h.add(s->velocity.angular);
    h.add(static_cast<std::uint64_t>(s->action ? 1 + actionIndex(*s->action) : 0));
    h.add(static_cast<std::uint64_t>(s->mdp));
    h.add(static_cast<std::uint64_t>(s->status));
    h.add(static_cast<std::uint64_t>(s->subgoalIndex));
    h.add(s->remainingDistance);
    h.add(static_cast<std::uint64_t>(s->decisions));
    h.add(static_cast<std::uint64_t>(s->actionChanges));
    h.add(static_cast<std::uint64_t>(s->blockedMoves));
  }
  for (const NavEvent& e : run.world.events()) {
    h.add(static_cast<std::uint64_t>(e.kind));
    h.add(static_cast<std::uint64_t>(e.agent.index1));
    h.add(static_cast<std::uint64_t>(e.subgoalIndex));
    h.add(static_cast<std::uint64_t>(e.kind == NavEventKind::BlockedMove ? static_cast<int>(e.blockedBy) : -1));
    h.add(e.userData);
  }
  for (const AgentId& id : run.world.movedAgents()) h.add(static_cast<std::uint64_t>(id.index1));
  return h.value;
}

TEST(NavWorldDeterminism, TheSameCallsGiveTheSameBitsInEveryWorld) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_NE(asset, nullptr);
  // A second asset, baked on its own, so that nothing may hang on the asset's address.
  tools::BakeOptions options;
  options.mapPath = sourcePath("samples/office/office.tmj");
  Result<tools::BakeOutput> baked = tools::bakeLevel(options);
  ASSERT_TRUE(baked.ok()) << baked.message();
  const auto other = std::make_shared<const NavAsset>(std::move(baked->asset));

  const int steps = 300;
  Result<NavWorld> madeA = NavWorld::create(asset);
  Result<NavWorld> madeB = NavWorld::create(other);
  ASSERT_TRUE(madeA.ok() && madeB.ok());
  ScriptedRun a{std::move(*madeA), {}, {}};
  ScriptedRun b{std::move(*madeB), {}, {}};
  std::vector<std::uint64_t> hashes;
  // Interleaved, so that any state shared between worlds would show.
  for (int k = 0; k < steps; ++k) {
    scriptStep(a, k);
    scriptStep(b, k);
    stepOnce(a.world);
    stepOnce(b.world);
    const std::uint64_t ha = stateHash(a);
    ASSERT_EQ(ha, stateHash(b)) << "the worlds differ after fixed step " << k + 1;
    hashes.push_back(ha);
  }
  EXPECT_EQ(a.world.agentCount(), 8u);
  // A third world, run alone afterwards, on the first asset.
  Result<NavWorld> madeC = NavWorld::create(asset);
  ASSERT_TRUE(madeC.ok());
  ScriptedRun c{std::move(*madeC), {}, {}};
  for (int k = 0; k < steps; ++k) {
    scriptStep(c, k);
    stepOnce(c.world);
    ASSERT_EQ(stateHash(c), hashes[static_cast<std::size_t>(k)]) << "the third world differs after step " << k + 1;
  }
  // The run did something worth comparing.
  std::set<std::uint64_t> distinct(hashes.begin(), hashes.end());
  EXPECT_GT(distinct.size(), static_cast<std::size_t>(steps - 10));
}

}  // namespace
}  // namespace sgrl::test
