#pragma once
// The per-thread state of TwoLevelSubgoalGraph queries (what TwoLevelQueryWorkspace
// hides) and the query's steps that read the graph's arrays. Not API.

#include <cstdint>
#include <limits>
#include <vector>

#include "sgrl/detail/portability.h"
#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/two_level_subgoal_graph.h"

namespace sgrl::detail {

/// One step of expanding an added edge into its intermediate subgoals (an explicit stack
/// walks the tree of halves in order).
struct TwoLevelExpandFrame {
  std::uint32_t value;  // edge index, or cell to emit (x | y << 16)
  std::uint8_t kind;    // 0 = edge forward, 1 = edge reversed, 2 = emit subgoal
};

/// Node arrays reset by a generation stamp, a 4-ary heap and the goal's connection.
struct TwoLevelQueryState {
  /// Everything the search reads of a node, in one aligned 32-byte record: its query
  /// state, plus a copy of its cell and edge ranges from the graph. The search touches
  /// nodes all over the graph, so one cache line per node is what matters; when a node is
  /// queued its line is already loaded and the start of its edge list can be prefetched.
  struct alignas(32) NodeState {
    double g;                 // +inf until reached; valid when stamp is this query's
    std::uint32_t stamp;      // query that last touched the node (else g, info are stale)
    std::uint32_t info;       // bit 0: expanded; bits 1..31: goal-link slot + 1 (0: none)
    std::uint32_t firstEdge;  // graph offsets_[id]
    std::uint32_t globalEnd;  // graph globalEnds_[id]
    std::uint32_t localEnd;   // local subgoal: offsets_[id + 1]; global one: globalEnd
    std::uint16_t x, y;       // its cell
  };
  /// Written only when a node's g improves, read when the path is traced back.
  struct NodeParent {
    std::uint32_t parent;
    std::uint32_t parentEdge;  // directed edge index that reached the node, or none
  };
  /// A node's cheapest link to the goal: cost, and the local subgoal it passes (or none)
  /// with the directed edge from that subgoal to the node.
  struct GoalLink {
    std::uint32_t node;
    std::uint32_t via;
    std::uint32_t viaEdge;
    double cost;
  };
  /// Open-list key (detail::QuadKeyHeap): f's bits, h as float bits (ties toward
  /// larger g), node id; one unsigned 128-bit integer so that one compare orders two.
  using HeapKey = UInt128;
  std::vector<NodeState> states;
  std::vector<NodeParent> parents;
  std::vector<HeapKey> heap;  // storage of the search heap (its size lives in the search)
  std::vector<GoalLink> goalLinks;
  std::vector<std::uint32_t> reversedPath;
  std::vector<TwoLevelExpandFrame> expandStack;
  std::uint32_t stamp = 0;
  std::size_t expanded = 0;
  std::uint64_t layoutSerial = 0;       // graph whose layout states copies (0: none)
  std::uint64_t cachedGraphSerial = 0;  // graph whose goal links goalLinks holds (0: none)
  Cell cachedGoal{-1, -1};
};

/// NodeState::info and node-id conventions of the query.
namespace TwoLevelQueryFlags {
constexpr std::uint32_t kNoNode = 0xFFFFFFFFu;
constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kExpanded = 1;  // NodeState::info bit 0
constexpr std::uint32_t slotInfo(std::size_t slot) { return static_cast<std::uint32_t>(slot + 1) << 1; }
constexpr bool hasGoalLink(std::uint32_t info) { return (info >> 1) != 0; }
constexpr std::uint32_t goalSlotOf(std::uint32_t info) { return (info >> 1) - 1; }
}  // namespace TwoLevelQueryFlags

/// The query steps of TwoLevelSubgoalGraph (a friend of it).
struct TwoLevelQuery {
  /// The A* of TwoLevelSubgoalGraph::findPath after snapping and the direct-path test
  /// (two_level_search.h). heuristic.begin(ws) is called once the goal links are known;
  /// heuristic(id, cell) must be a consistent lower bound on the distance from subgoal id
  /// (or the start, id subgoalCount()) at cell to the goal.
  template <class Heuristic>
  static PathStatus search(const TwoLevelSubgoalGraph& graph, Cell start, Cell goal, TwoLevelQueryState& ws,
                           GridPath& out, Heuristic& heuristic);
  /// Starts a query in ws: new stamp, node records of this graph.
  static void prepare(const TwoLevelSubgoalGraph& graph, TwoLevelQueryState& ws);
  /// Marks every node with a link to the goal (see the definition).
  static void linkGoal(const TwoLevelSubgoalGraph& graph, Cell goal, std::uint32_t goalCode, TwoLevelQueryState& ws);
  /// Appends the intermediate subgoals of directed edge `edge` (from its source to its
  /// target, or the reverse), none for an edge of the simple graph; stack is scratch.
  static void appendMidpoints(const TwoLevelSubgoalGraph& graph, std::uint32_t edge, bool reversed,
                              std::vector<TwoLevelExpandFrame>& stack, std::vector<Cell>& out);
};

}  // namespace sgrl::detail
