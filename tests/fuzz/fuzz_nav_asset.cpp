// Fuzzes the baked level loader (NavAsset::load: .nav bytes -> validated asset).
// Contract: an asset or an error naming the source, never a crash, hang or exception;
// an accepted asset is usable: its layers have the grid's shape, path queries stay in
// bounds and end (Found paths run from the snapped start to the snapped goal with a
// finite length), both policies pick an action in range, and it serializes to bytes
// that load again and serialize to the same bytes.
//
// Most mutations only break a CRC-32, so each input is also loaded a second time with
// its file_size field set to its length and every CRC recomputed
// (tests/support/nav_asset_bytes.h), when its header and section table can be read:
// that sends the mutations on to the structural checks of every section.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "../support/nav_asset_bytes.h"
#include "fuzz_check.h"
#include "sgrl/nav_asset.h"

namespace {

using namespace sgrl;
using fuzz::check;

void checkPath(const NavAsset& asset, Cell start, Cell goal, NavQueryWorkspace& ws) {
  GridPath path;
  const PathStatus status = asset.findPath(start, goal, ws, path);
  check(status == path.status, "findPath's status differs from out.status");
  const Grid& grid = asset.planningGrid();
  if (status != PathStatus::Found) {
    check(status == PathStatus::StartBlocked || status == PathStatus::GoalBlocked || status == PathStatus::Unreachable,
          "findPath returned an unknown status");
    return;
  }
  check(!path.waypoints.empty(), "a found path has no waypoints");
  check(path.waypoints.front() == path.start && path.waypoints.back() == path.goal,
        "a found path does not run from the snapped start to the snapped goal");
  for (const Cell& c : path.waypoints) check(grid.inBounds(c.x, c.y), "a waypoint lies outside the grid");
  check(std::isfinite(path.length) && path.length >= 0.0, "a found path's length is not finite and >= 0");
}

void checkUsable(const NavAsset& asset, const std::string& source) {
  const Grid& grid = asset.grid();
  fuzz::checkGrid(grid);
  check(asset.planningGrid().width() == grid.width() && asset.planningGrid().height() == grid.height(),
        "the planning grid's shape differs from the grid's");
  check(asset.distanceMap().grid() == grid, "the distance map is not of the asset's grid");
  for (std::size_t i = 0; i < grid.cellCount(); ++i)
    check(grid.cells()[i] == 0 || asset.planningGrid().cells()[i] != 0, "an obstacle is free in the planning grid");
  check(asset.simpleGraph() || asset.twoLevelGraph() || asset.hierarchy(), "an accepted asset has no graph");
  check(asset.formatVersion() >= 1 && asset.formatVersion() <= NavAsset::kFormatVersion, "odd format version");
  check(!asset.sections().empty(), "a loaded asset lists no sections");

  NavQueryWorkspace ws;
  const int w = grid.width(), h = grid.height();
  const Cell corners[4] = {{0, 0}, {w - 1, h - 1}, {w - 1, 0}, {0, h - 1}};
  checkPath(asset, corners[0], corners[1], ws);
  checkPath(asset, corners[2], corners[3], ws);
  checkPath(asset, {w / 2, h / 2}, corners[1], ws);
  checkPath(asset, {w / 3, h - 1 - h / 3}, {w / 2, h / 4}, ws);
  checkPath(asset, {-5, -5}, {w + 5, h + 5}, ws);  // outside: snapped or blocked, never out of bounds

  const Policy& sa = asset.saPolicy().policy;
  const Policy& oa = asset.oaPolicy().policy;
  check(sa.mdp() == MdpKind::SubgoalApproaching && sa.actionCount() == 3, "the SA policy is not a 3-action SA policy");
  check(oa.mdp() == MdpKind::ObstacleAvoiding && oa.actionCount() == 3, "the OA policy is not a 3-action OA policy");
  const double saState[2] = {2.5, -0.7};
  const double oaState[6] = {0.4, 1.0, 2.5, 0.2, 3.0, 5.0};
  const Result<Action> saAction = sa.greedyAction(saState);
  const Result<Action> oaAction = oa.greedyAction(oaState, Action::Left);
  check(saAction.ok() && oaAction.ok(), "an accepted policy refuses a state of its input count");
  const int a = actionIndex(*saAction);
  const int b = actionIndex(*oaAction);
  check(a >= 0 && a < 3 && b >= 0 && b < 3, "greedy action out of range");
  for (double weight : oa.weights()) check(std::isfinite(weight), "an accepted policy holds a non-finite weight");

  const std::vector<std::uint8_t> bytes = asset.serialize();
  const Result<NavAsset> again = NavAsset::load(bytes.data(), bytes.size(), source + " (re-serialized)");
  if (!again.ok()) fuzz::contractBroken("a loaded asset, serialized, does not load again", again.message());
  check(again->serialize() == bytes, "serialize(load(serialize(asset))) differs from serialize(asset)");
}

void loadAndCheck(const std::uint8_t* data, std::size_t size, const std::string& source) {
  const Result<NavAsset> loaded = NavAsset::load(data, size, source);
  fuzz::checkOkOrNamedError(loaded, source);
  if (loaded.ok()) checkUsable(*loaded, source);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  loadAndCheck(data, size, "fuzz-input.nav");
  // The same bytes with a consistent file size and every CRC recomputed.
  if (size < sgrl::test::nav::kHeaderSize) return 0;
  sgrl::test::nav::Bytes sealed(data, data + size);
  sgrl::test::nav::putU64(sealed, sgrl::test::nav::kFileSizeOffset, sealed.size());
  if (!sgrl::test::nav::reseal(sealed)) return 0;
  if (sealed == sgrl::test::nav::Bytes(data, data + size)) return 0;
  loadAndCheck(sealed.data(), sealed.size(), "fuzz-resealed.nav");
  return 0;
}
