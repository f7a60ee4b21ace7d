#pragma once
// The baked level: one `.nav` asset holds everything the runtime needs to navigate a
// map (paper 3.2, Fig. 2, the offline part of SG-RL), so that a game loads it in
// milliseconds instead of rebuilding graphs at start-up:
//   - the grid (after down-sampling), its cell size and origin;
//   - the exact distance map;
//   - the alert settings (robot radius, safety distance) and the planning grid they give;
//   - the subgoal graph of one kind (simple, two-level, or the hierarchy with its
//     distance table or contraction), with every array its queries read;
//   - the SA and OA policies with their training details;
//   - the bake's settings and provenance (tool version, source file name and SHA-256).
//
// `sgrl bake` (editor_tools/) writes assets; NavAsset loads them from memory (games own
// their file I/O, packed archives included) or from a path. The byte layout, what is
// stored and what is recomputed at load, and the versioning rules are in
// docs/asset-format.md.
//
// Loading checks every size, offset, count, CRC-32 and cross-reference before use (node
// indices in range, CSR offsets monotone and ending at the edge count, edge expansions
// that terminate, finite policy weights of the right shape, layers that match the grid,
// a distance map equal to the exact transform of the grid, recomputed)
// and is all or nothing: an error value names the file, the section, the field and the
// fix, and no half-loaded asset exists. A loaded asset answers every path query exactly
// as the freshly built graph does.
//
// Thread safety: a NavAsset is immutable; any number of threads may query it at once,
// each with its own NavQueryWorkspace.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "sgrl/alert_areas.h"
#include "sgrl/distance_map.h"
#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/policy.h"
#include "sgrl/result.h"
#include "sgrl/subgoal_graph.h"
#include "sgrl/subgoal_hierarchy.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl {

/// Which subgoal graph an asset holds.
enum class NavGraphKind {
  Simple,     ///< SubgoalGraph, the paper's SSG
  TwoLevel,   ///< TwoLevelSubgoalGraph
  Hierarchy,  ///< SubgoalHierarchy (distance table, contraction or two-level search)
};
/// "simple", "two-level", "hierarchy" (the names `sgrl bake --graph` takes).
const char* navGraphKindName(NavGraphKind kind);

/// One named text value: bake settings and provenance, policy training details. The
/// value is JSON text (a number, true/false, or a quoted string), as the tools print it.
struct NavTextField {
  std::string key;
  std::string value;
  friend bool operator==(const NavTextField& a, const NavTextField& b) { return a.key == b.key && a.value == b.value; }
  friend bool operator!=(const NavTextField& a, const NavTextField& b) { return !(a == b); }
};

/// A trained policy and how it was trained (the "training" object of its policy file).
struct NavPolicy {
  Policy policy;
  std::vector<NavTextField> training;
};

/// One section of a loaded asset, as its section table lists it.
struct NavSectionInfo {
  std::string type;  ///< four characters, e.g. "GRID"
  bool critical = true;
  bool known = true;  ///< false for an optional section this version skipped
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  std::uint32_t crc32 = 0;
};

/// What NavAsset::build turns into an asset.
struct NavAssetInput {
  Grid grid;            ///< the map, after down-sampling; cell size and origin in world units
  AlertSettings alert;  ///< robot radius and safety distance, world units
  NavGraphKind graphKind = NavGraphKind::Hierarchy;
  SubgoalHierarchySettings hierarchy;  ///< used when graphKind is Hierarchy
  NavPolicy sa;                        ///< subgoal-approaching policy (2 inputs)
  NavPolicy oa;                        ///< obstacle-avoiding policy (6 inputs)
  std::vector<NavTextField> bakeInfo;  ///< settings and provenance, stored as given (keep it free of time stamps)
};

/// Stages of NavAsset::build, reported as each one begins.
enum class NavBuildStage { DistanceMap, AlertAreas, Graph, Done };
/// "distance map", "alert areas", "graph", "done".
const char* navBuildStageName(NavBuildStage stage);

/// Query scratch for any asset (holds the workspace of each graph kind; only the one
/// the asset uses grows). One per thread.
struct NavQueryWorkspace {
  SubgoalQueryWorkspace simple;
  TwoLevelQueryWorkspace twoLevel;
  SubgoalHierarchyWorkspace hierarchy;
};

class NavAsset {
 public:
  /// The format version this runtime writes, and the newest it reads.
  static constexpr std::uint32_t kFormatVersion = 1;

  NavAsset() = default;  ///< empty: no grid, no graph; use build() or load

  /// Builds the distance map, alert areas and graph of input.grid. Fails (naming the
  /// setting) when the grid is empty or over DistanceMap::kMaxSide cells a side, when
  /// the alert settings are not finite, positive radius and non-negative safety, when
  /// they leave no free planning cell, or when a policy has the wrong number of inputs.
  /// progress, if set, is called as each stage begins. Deterministic.
  static Result<NavAsset> build(NavAssetInput input, const std::function<void(NavBuildStage)>& progress = {});

  /// Loads an asset from bytes (copied; the caller may free them afterwards). source
  /// names the asset in error messages (a file name, an archive entry).
  static Result<NavAsset> load(const std::uint8_t* data, std::size_t size, const std::string& source = "<memory>");
  /// Reads the file at path whole, then load().
  static Result<NavAsset> loadFile(const std::string& path);
  /// The asset's bytes in format kFormatVersion. The same asset gives the same bytes.
  std::vector<std::uint8_t> serialize() const;

  /// Format version of the file this asset was loaded from (kFormatVersion if built).
  std::uint32_t formatVersion() const { return formatVersion_; }
  /// The map: blocked cells are obstacles. Cell size and origin in world units.
  const Grid& grid() const { return grid_; }
  const DistanceMap& distanceMap() const { return distanceMap_; }
  const AlertSettings& alert() const { return alert_; }
  /// Obstacles plus alert cells blocked (the grid the graph was built on).
  const Grid& planningGrid() const { return planning_; }

  NavGraphKind graphKind() const;
  /// The graph of the asset's kind; the other two return nullptr.
  const SubgoalGraph* simpleGraph() const { return std::get_if<SubgoalGraph>(&graph_); }
  const TwoLevelSubgoalGraph* twoLevelGraph() const { return std::get_if<TwoLevelSubgoalGraph>(&graph_); }
  const SubgoalHierarchy* hierarchy() const { return std::get_if<SubgoalHierarchy>(&graph_); }
  std::size_t subgoalCount() const;
  std::size_t edgeCount() const;
  /// A one-line description of the graph, e.g. "hierarchy (distance-table search)".
  std::string graphDescription() const;

  /// The graph's findPath (same contract as SubgoalGraph::findPath) in cells.
  PathStatus findPath(Cell start, Cell goal, NavQueryWorkspace& workspace, GridPath& out,
                      int snapRadius = kDefaultSnapRadius) const;

  const NavPolicy& saPolicy() const { return sa_; }
  const NavPolicy& oaPolicy() const { return oa_; }
  /// Bake settings and provenance, in the order stored.
  const std::vector<NavTextField>& bakeInfo() const { return bakeInfo_; }
  /// Value of a bake field, or empty when absent.
  std::string bakeValue(std::string_view key) const;
  /// Sections as the loaded file listed them (empty for an asset made by build()).
  const std::vector<NavSectionInfo>& sections() const { return sections_; }

 private:
  friend class NavAssetReader;
  friend class NavAssetWriter;

  std::uint32_t formatVersion_ = kFormatVersion;
  Grid grid_;
  DistanceMap distanceMap_;
  AlertSettings alert_;
  Grid planning_;
  std::variant<std::monostate, SubgoalGraph, TwoLevelSubgoalGraph, SubgoalHierarchy> graph_;
  NavPolicy sa_, oa_;
  std::vector<NavTextField> bakeInfo_;
  std::vector<NavSectionInfo> sections_;
};

}  // namespace sgrl
