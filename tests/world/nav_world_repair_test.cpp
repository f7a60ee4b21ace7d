// ObstaclePlanning::Repair: obstacles written into the world's planning. Checked against
// full rebuilds: the covered cells by exact polygon clipping (computed here), the
// planning grid by DistanceMap::build + planningGrid of the level with those cells
// blocked, the plans by grid A* on that grid; and removal against the asset itself.
#include <random>

#include "sgrl/alert_areas.h"
#include "sgrl/distance_map.h"
#include "sgrl/grid_astar.h"
#include "world_test_support.h"

namespace sgrl::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct RepairObstacle {
  ObstacleShape shape;
  Placement placement;
};

/// Area of a convex polygon clipped to the square [x0, x1] x [y0, y1] (Sutherland-Hodgman).
double clippedArea(std::vector<Vec2> polygon, double x0, double y0, double x1, double y1) {
  const auto clip = [&](auto inside, auto cross) {
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      if (inside(b)) {
        if (!inside(a)) out.push_back(cross(a, b));
        out.push_back(b);
      } else if (inside(a)) {
        out.push_back(cross(a, b));
      }
    }
    polygon = out;
  };
  const auto atX = [](double x) {
    return [x](Vec2 a, Vec2 b) { return Vec2{x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)}; };
  };
  const auto atY = [](double y) {
    return [y](Vec2 a, Vec2 b) { return Vec2{a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y}; };
  };
  clip([&](Vec2 p) { return p.x >= x0; }, atX(x0));
  clip([&](Vec2 p) { return p.x <= x1; }, atX(x1));
  clip([&](Vec2 p) { return p.y >= y0; }, atY(y0));
  clip([&](Vec2 p) { return p.y <= y1; }, atY(y1));
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return std::abs(twice) / 2.0;
}

/// Does the obstacle overlap the cell with positive area (computed independently of the world)?
bool covers(const RepairObstacle& o, const Grid& grid, int x, int y) {
  const double s = grid.cellSize();
  const double x0 = grid.origin().x + x * s, y0 = grid.origin().y + y * s, x1 = x0 + s, y1 = y0 + s;
  if (const auto* circle = std::get_if<CircleShape>(&o.shape)) {
    // The disk meets the open square iff its centre is inside or an edge passes nearer than r.
    const Vec2 c = o.placement.position;
    if (c.x > x0 && c.x < x1 && c.y > y0 && c.y < y1) return true;
    const auto segmentDistance = [&](Vec2 a, Vec2 b) {
      const double t = std::clamp(((c.x - a.x) * (b.x - a.x) + (c.y - a.y) * (b.y - a.y)) / (s * s), 0.0, 1.0);
      return std::hypot(a.x + t * (b.x - a.x) - c.x, a.y + t * (b.y - a.y) - c.y);
    };
    const Vec2 corners[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    for (int i = 0; i < 4; ++i)
      if (segmentDistance(corners[i], corners[(i + 1) % 4]) < circle->radius) return true;
    return false;
  }
  std::vector<Vec2> local;
  if (const auto* box = std::get_if<BoxShape>(&o.shape))
    local = {{-box->halfWidth, -box->halfHeight},
             {box->halfWidth, -box->halfHeight},
             {box->halfWidth, box->halfHeight},
             {-box->halfWidth, box->halfHeight}};
  else
    local = std::get<PolygonShape>(o.shape).vertices;
  std::vector<Vec2> world;
  for (const Vec2& v : local)
    world.push_back({o.placement.position.x + std::cos(o.placement.angle) * v.x - std::sin(o.placement.angle) * v.y,
                     o.placement.position.y + std::sin(o.placement.angle) * v.x + std::cos(o.placement.angle) * v.y});
  return clippedArea(world, x0, y0, x1, y1) > 1e-9 * s * s;
}

/// The planning grid of the level with every cell the obstacles cover blocked, by full rebuild.
Grid rebuiltPlanningGrid(const NavAsset& asset, const std::vector<RepairObstacle>& obstacles) {
  Grid level = asset.grid();
  for (int y = 0; y < level.height(); ++y)
    for (int x = 0; x < level.width(); ++x)
      for (const RepairObstacle& o : obstacles)
        if (covers(o, level, x, y)) level.setBlocked(x, y);
  Result<DistanceMap> map = DistanceMap::build(level);
  EXPECT_TRUE(map.ok());
  return planningGrid(*map, asset.alert());
}

std::size_t differingCells(const Grid& a, const Grid& b) {
  EXPECT_EQ(a.width(), b.width());
  EXPECT_EQ(a.height(), b.height());
  std::size_t differ = 0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x) differ += a.blocked(x, y) != b.blocked(x, y);
  return differ;
}

RepairObstacle randomObstacle(std::mt19937_64& rng, const Grid& grid) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Placement placement{{grid.origin().x + unit(rng) * grid.width() * grid.cellSize(),
                             grid.origin().y + unit(rng) * grid.height() * grid.cellSize()},
                            unit(rng) * 2.0 * kPi};
  switch (rng() % 3) {
    case 0: return {BoxShape{0.2 + 1.8 * unit(rng), 0.2 + 1.8 * unit(rng)}, placement};
    case 1: return {CircleShape{0.2 + 1.3 * unit(rng)}, placement};
    default: {
      PolygonShape polygon;
      const int sides = 3 + static_cast<int>(rng() % 5);
      const double radius = 0.4 + 1.6 * unit(rng);
      for (int i = 0; i < sides; ++i)
        polygon.vertices.push_back(
            {radius * std::cos(2.0 * kPi * i / sides), 0.6 * radius * std::sin(2.0 * kPi * i / sides)});
      return {polygon, placement};
    }
  }
}

/// Plans with a probe agent between random free cells of expected and compares each plan's
/// octile length with grid A* on expected; returns the number of queries checked.
int checkPlansAgainstAStar(NavWorld& world, AgentId probe, const Grid& expected, std::mt19937_64& rng, int queries) {
  GridAStarWorkspace astarWorkspace;
  int checked = 0;
  for (int attempt = 0; attempt < 40 * queries && checked < queries; ++attempt) {
    const Cell start{static_cast<int>(rng() % static_cast<unsigned>(expected.width())),
                     static_cast<int>(rng() % static_cast<unsigned>(expected.height()))};
    const Cell goal{static_cast<int>(rng() % static_cast<unsigned>(expected.width())),
                    static_cast<int>(rng() % static_cast<unsigned>(expected.height()))};
    if (expected.blocked(start.x, start.y) || expected.blocked(goal.x, goal.y)) continue;
    const Vec2 from = expected.cellCenter(start.x, start.y), to = expected.cellCenter(goal.x, goal.y);
    if (!world.teleport(probe, {from.x, from.y, 0.0}).ok()) continue;  // a sensed-only obstacle may be there
    Result<GoalPlan> plan = world.setGoal(probe, to);
    EXPECT_TRUE(plan.ok()) << plan.message();
    const GridPath truth = gridAStar(expected, start, goal, astarWorkspace, 0);
    EXPECT_EQ(plan->status != AgentStatus::Unreachable, truth.found())
        << "from (" << start.x << ", " << start.y << ") to (" << goal.x << ", " << goal.y << ")";
    if (truth.found() && plan->status != AgentStatus::Unreachable) {
      std::vector<Cell> cells{start};
      for (const Vec2& p : stateOf(world, probe).subgoals) cells.push_back(world.planningGrid().worldToCell(p));
      EXPECT_NEAR(waypointLength(cells), truth.length, 1e-9);
      for (const Cell& c : cells) EXPECT_FALSE(expected.blocked(c.x, c.y));
    }
    ++checked;
  }
  return checked;
}

/// Random adds, moves and removes of Repair obstacles; after each, the world's planning
/// grid equals a full rebuild; at the end, plans equal grid A* on it.
void checkRandomEdits(const std::shared_ptr<const NavAsset>& asset, Vec2 probeStart, std::uint64_t seed) {
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  std::mt19937_64 rng(seed);
  std::vector<std::pair<ObstacleId, RepairObstacle>> live;
  const auto expectedNow = [&] {
    std::vector<RepairObstacle> obstacles;
    for (const auto& entry : live) obstacles.push_back(entry.second);
    return rebuiltPlanningGrid(*asset, obstacles);
  };
  for (int round = 0; round < 24; ++round) {
    const unsigned action = live.empty() ? 0u : static_cast<unsigned>(rng() % 3);
    if (action == 0) {
      const RepairObstacle o = randomObstacle(rng, asset->grid());
      Result<ObstacleId> id = world.addObstacle(o.shape, o.placement, ObstaclePlanning::Repair);
      ASSERT_TRUE(id.ok()) << id.message();
      live.emplace_back(*id, o);
    } else if (action == 1) {
      auto& entry = live[rng() % live.size()];
      const RepairObstacle moved = randomObstacle(rng, asset->grid());
      entry.second.placement = moved.placement;
      ASSERT_TRUE(world.moveObstacle(entry.first, moved.placement).ok());
    } else {
      const std::size_t index = rng() % live.size();
      ASSERT_TRUE(world.removeObstacle(live[index].first).ok());
      live.erase(live.begin() + static_cast<std::ptrdiff_t>(index));
    }
    ASSERT_EQ(differingCells(world.planningGrid(), expectedNow()), 0u) << "after round " << round;
  }
  const Grid expected = expectedNow();
  Result<AgentId> probe = world.addAgent(agentAt(probeStart.x, probeStart.y));
  ASSERT_TRUE(probe.ok()) << "pick a seed whose obstacles leave the probe's spawn free: " << probe.message();
  EXPECT_EQ(checkPlansAgainstAStar(world, *probe, expected, rng, 60), 60);
}

TEST(NavWorldRepair, PlanningGridAndPlansEqualAFullRebuildAsObstaclesComeMoveAndGo) {
  checkRandomEdits(officeAsset(), {3.5, 3.5}, 12);
}

/// A 40 x 30 room of 0.25-unit cells with pillars: with alert 0.3 + 0.1 obstacles cover
/// many cells and the alert reaches two cells out.
Grid pillarRoom() {
  std::vector<std::string> rows = openRoomRows(40);
  rows.resize(30);
  rows.back() = std::string(40, '@');
  for (int y = 6; y < 24; y += 8)
    for (int x = 6; x < 34; x += 9) rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '@';
  Grid grid = gridFromRows(rows);
  grid.setCellSize(0.25);
  return grid;
}

TEST(NavWorldRepair, TheSameHoldsWithSmallCellsAndAnOffsetOrigin) {
  Grid grid = pillarRoom();
  grid.setOrigin({-3.0, 2.0});
  Result<NavAsset> built = NavAsset::build(makeInput(grid, NavGraphKind::Simple, AlertSettings{0.3, 0.1}));
  ASSERT_TRUE(built.ok()) << built.message();
  checkRandomEdits(std::make_shared<const NavAsset>(std::move(*built)), {-2.0, 3.0}, 3);
}

TEST(NavWorldRepair, TheSameHoldsUnderTheFaceClearanceRule) {
  // The pillar room with the alert measured to the cells' faces: the repair's reach must
  // cover half a cell diagonal more than the threshold.
  const Grid grid = pillarRoom();
  AlertSettings alert{0.3, 0.1};
  alert.clearance = ClearanceRule::CellFaces;
  Result<NavAsset> built = NavAsset::build(makeInput(grid, NavGraphKind::Simple, alert));
  ASSERT_TRUE(built.ok()) << built.message();
  ASSERT_EQ(built->alert().clearance, ClearanceRule::CellFaces);
  checkRandomEdits(std::make_shared<const NavAsset>(std::move(*built)), {1.0, 1.0}, 5);
}

TEST(NavWorldRepair, RemovingEveryObstacleRestoresTheAssetsPlanningAndPlans) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  SGRL_MAKE_WORLD(untouched, asset);
  std::mt19937_64 rng(5);
  std::vector<ObstacleId> ids;
  for (int i = 0; i < 12; ++i) {  // overlapping ones too: cover counts, not flags
    const RepairObstacle o = randomObstacle(rng, asset->grid());
    ids.push_back(*world.addObstacle(o.shape, o.placement, ObstaclePlanning::Repair));
  }
  ASSERT_GT(differingCells(world.planningGrid(), asset->planningGrid()), 0u);
  std::shuffle(ids.begin(), ids.end(), rng);
  for (ObstacleId id : ids) ASSERT_TRUE(world.removeObstacle(id).ok());
  EXPECT_EQ(differingCells(world.planningGrid(), asset->planningGrid()), 0u);
  // The same plans, bit for bit, as a world that never had them.
  const AgentId a = *world.addAgent(agentAt(3.5, 3.5)), b = *untouched.addAgent(agentAt(3.5, 3.5));
  for (const Vec2 goal : {Vec2{46.5, 46.5}, Vec2{10.5, 40.5}, Vec2{40.5, 4.5}}) {
    ASSERT_TRUE(world.setGoal(a, goal).ok());
    ASSERT_TRUE(untouched.setGoal(b, goal).ok());
    const AgentState sa = stateOf(world, a), sb = stateOf(untouched, b);
    ASSERT_EQ(sa.subgoals.size(), sb.subgoals.size());
    for (std::size_t i = 0; i < sa.subgoals.size(); ++i) {
      EXPECT_EQ(sa.subgoals[i].x, sb.subgoals[i].x);
      EXPECT_EQ(sa.subgoals[i].y, sb.subgoals[i].y);
    }
  }
}

TEST(NavWorldRepair, SensedOnlyObstaclesLeavePlanningAlone) {
  const std::shared_ptr<const NavAsset> asset = officeAsset();
  ASSERT_TRUE(asset);
  SGRL_MAKE_WORLD(world, asset);
  std::mt19937_64 rng(9);
  for (int i = 0; i < 6; ++i) {
    const RepairObstacle o = randomObstacle(rng, asset->grid());
    ASSERT_TRUE(world.addObstacle(o.shape, o.placement).ok());
  }
  EXPECT_EQ(differingCells(world.planningGrid(), asset->planningGrid()), 0u);
}

TEST(NavWorldRepair, ACorridorClosedByARepairObstacleIsUnreachableUntilItIsRemoved) {
  // Two rooms joined by one corridor three cells wide; alert 0.3 + 0.0 keeps it plannable.
  const std::vector<std::string> rows = {
      "@@@@@@@@@@@@@@@@@@@@@@@",  //
      "@.........@@@.........@",  //
      "@.........@@@.........@",  //
      "@.....................@",  //
      "@.....................@",  //
      "@.....................@",  //
      "@.........@@@.........@",  //
      "@.........@@@.........@",  //
      "@@@@@@@@@@@@@@@@@@@@@@@",  //
  };
  Result<NavAsset> built =
      NavAsset::build(makeInput(gridFromRows(rows), NavGraphKind::Simple, AlertSettings{0.3, 0.0}));
  ASSERT_TRUE(built.ok()) << built.message();
  const auto asset = std::make_shared<const NavAsset>(std::move(*built));
  SGRL_MAKE_WORLD(world, asset);
  const AgentId npc = *world.addAgent(agentAt(2.5, 4.5));
  ASSERT_EQ(world.setGoal(npc, {20.5, 4.5})->status, AgentStatus::Moving);
  // A sensed-only box in the corridor: plans still go through it.
  const ObstacleShape box = BoxShape{0.5, 1.5};
  const ObstacleId sensed = *world.addObstacle(box, {{11.5, 4.5}, 0.0});
  EXPECT_EQ(world.setGoal(npc, {20.5, 4.5})->status, AgentStatus::Moving);
  ASSERT_TRUE(world.removeObstacle(sensed).ok());
  const ObstacleId wall = *world.addObstacle(box, {{11.5, 4.5}, 0.0}, ObstaclePlanning::Repair);
  EXPECT_EQ(world.setGoal(npc, {20.5, 4.5})->status, AgentStatus::Unreachable);
  // Moved to the far room's corner: open again, and the corner is now blocked.
  ASSERT_TRUE(world.moveObstacle(wall, {{19.5, 2.5}, 0.0}).ok());
  EXPECT_EQ(world.setGoal(npc, {20.5, 4.5})->status, AgentStatus::Moving);
  EXPECT_TRUE(world.planningGrid().blocked(19, 2));
  ASSERT_TRUE(world.removeObstacle(wall).ok());
  EXPECT_EQ(differingCells(world.planningGrid(), asset->planningGrid()), 0u);
}

}  // namespace
}  // namespace sgrl::test
