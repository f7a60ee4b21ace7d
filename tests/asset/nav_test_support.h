#pragma once
// Shared pieces of the .nav asset tests: small maps, inputs with the bundled policies,
// building and loading with assertions, and path comparison.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "bake/bake.h"
#include "nav_asset_bytes.h"
#include "sgrl/nav_asset.h"

namespace sgrl::test {

/// Rows top-down ('@' or 'T' blocked, anything else free), as in a MovingAI map.
inline Grid gridFromRows(const std::vector<std::string>& rows, double cellSize = 1.0, Vec2 origin = {}) {
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  Grid grid(w, h, cellSize, origin);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x)
      if (rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)] == '@' ||
          rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)] == 'T')
        grid.setBlocked(x, h - 1 - r);
  return grid;
}

/// A deterministic room-and-corridor map of side cells (walls every 6 cells with doors,
/// a few pillars): enough corners for global subgoals, shortcuts and a distance table.
inline Grid roomsGrid(int side) {
  Grid grid(side, side);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const bool border = x == 0 || y == 0 || x == side - 1 || y == side - 1;
      const bool wallX = x % 6 == 0 && (y % 6 != 3) && (y * 7 + x) % 11 != 0;
      const bool wallY = y % 6 == 0 && (x % 6 != 2) && (x * 5 + y) % 13 != 0;
      const bool pillar = (x * 31 + y * 17) % 29 == 0 && x % 6 != 0 && y % 6 != 0;
      if (border || wallX || wallY || pillar) grid.setBlocked(x, y);
    }
  return grid;
}

/// Alert settings that make no alert cell on a grid of 1-unit cells (0.5 < 1 cell).
inline AlertSettings noAlertCells() { return AlertSettings{0.3, 0.2}; }

inline NavPolicy bundledPolicy(MdpKind mdp) {
  Result<NavPolicy> policy = tools::bundledNavPolicy(mdp);
  EXPECT_TRUE(policy.ok()) << (policy.ok() ? "" : policy.message());
  return policy.ok() ? *policy : NavPolicy{};
}

inline NavAssetInput makeInput(Grid grid, NavGraphKind kind, AlertSettings alert = noAlertCells(),
                               HierarchySearch search = HierarchySearch::Automatic) {
  NavAssetInput input;
  input.grid = std::move(grid);
  input.alert = alert;
  input.graphKind = kind;
  input.hierarchy.search = search;
  input.sa = bundledPolicy(MdpKind::SubgoalApproaching);
  input.oa = bundledPolicy(MdpKind::ObstacleAvoiding);
  input.bakeInfo = {{"tool", "\"sgrl test\""}, {"seed", "7"}};
  return input;
}

/// Builds or fails the calling test (check with ASSERT_NO_FATAL_FAILURE or HasFatalFailure).
inline NavAsset buildOrFail(NavAssetInput input) {
  Result<NavAsset> built = NavAsset::build(std::move(input));
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.message());
  return built.ok() ? std::move(*built) : NavAsset{};
}

inline Result<NavAsset> loadBytes(const nav::Bytes& bytes, const std::string& source = "test.nav") {
  return NavAsset::load(bytes.data(), bytes.size(), source);
}

/// Serialized bytes of a small asset (20 x 20 rooms map) of the given graph.
inline nav::Bytes smallAssetBytes(NavGraphKind kind = NavGraphKind::Simple,
                                  HierarchySearch search = HierarchySearch::Automatic, int side = 20) {
  return buildOrFail(makeInput(roomsGrid(side), kind, noAlertCells(), search)).serialize();
}

/// Expects loading to fail with a message that names the source and contains every needle.
inline ::testing::AssertionResult rejects(const nav::Bytes& bytes, const std::vector<std::string>& needles,
                                          const std::string& source = "crafted.nav") {
  Result<NavAsset> loaded = loadBytes(bytes, source);
  if (loaded.ok()) return ::testing::AssertionFailure() << "the asset loaded";
  const std::string& message = loaded.message();
  if (message.find(source) == std::string::npos)
    return ::testing::AssertionFailure() << "the message does not name the source: " << message;
  for (const std::string& needle : needles)
    if (message.find(needle) == std::string::npos)
      return ::testing::AssertionFailure() << "the message lacks '" << needle << "': " << message;
  return ::testing::AssertionSuccess() << message;
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Same status, same snapped ends, same waypoints, same length bit for bit.
inline ::testing::AssertionResult samePath(const GridPath& a, const GridPath& b) {
  if (a.status != b.status)
    return ::testing::AssertionFailure() << "status " << toString(a.status) << " vs " << toString(b.status);
  if (!(a.start == b.start) || !(a.goal == b.goal)) return ::testing::AssertionFailure() << "snapped ends differ";
  if (a.waypoints != b.waypoints)
    return ::testing::AssertionFailure() << "waypoints differ (" << a.waypoints.size() << " vs " << b.waypoints.size()
                                         << ")";
  if (!sameBits(a.length, b.length))
    return ::testing::AssertionFailure() << "length " << a.length << " vs " << b.length << " (not bit-identical)";
  return ::testing::AssertionSuccess();
}

}  // namespace sgrl::test
