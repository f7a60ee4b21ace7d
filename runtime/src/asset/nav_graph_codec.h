#pragma once
// Writes and reads the subgoal graphs' arrays in a .nav asset (sections SSGR, TLSG,
// SGHI of docs/asset-format.md). Reading rebuilds nothing expensive: only the cell
// clearances (one linear pass over the planning grid, which also yields the subgoal
// list that the stored arrays are checked against) and a few derived counts. Every
// stored index, offset and expansion link is checked first, so that a query on a loaded
// graph stays in bounds and every edge expansion terminates, whatever the file holds.

#include "asset/byte_io.h"
#include "sgrl/result.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {

class NavGraphCodec {
 public:
  static void writeSimple(asset::ByteWriter& out, const SubgoalGraph& graph);
  static void writeTwoLevel(asset::ByteWriter& out, const TwoLevelSubgoalGraph& graph);
  /// The hierarchy's own arrays (its two-level graph goes into its own section).
  static void writeHierarchy(asset::ByteWriter& out, const SubgoalHierarchy& hierarchy);

  /// planning: the asset's planning grid; clearance: SubgoalClearance(planning).
  /// False (the reader holds the error) on any inconsistency.
  static bool readSimple(asset::ByteReader& in, const Grid& planning, SubgoalClearance clearance, SubgoalGraph& out);
  static bool readTwoLevel(asset::ByteReader& in, const Grid& planning, SubgoalClearance clearance,
                           TwoLevelSubgoalGraph& out);
  static bool readHierarchy(asset::ByteReader& in, TwoLevelSubgoalGraph twoLevel, SubgoalHierarchy& out);
  static bool checkLandmarks(asset::ByteReader& in, const TwoLevelSubgoalGraph& twoLevel,
                             const std::vector<std::uint32_t>& landmarks, const std::vector<std::uint32_t>& distance);
};

}  // namespace sgrl
