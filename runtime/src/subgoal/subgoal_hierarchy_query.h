#pragma once
// The per-thread state of SubgoalHierarchy queries (what SubgoalHierarchyWorkspace
// hides) and the query's steps that read the hierarchy's arrays. Not API.

#include <cstdint>
#include <vector>

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/subgoal_hierarchy.h"
#include "subgoal/two_level_query.h"

namespace sgrl::detail {

/// Node arrays reset by a generation stamp, two heaps, the seeds and contacts of both
/// sides, and the expansion stacks.
struct SubgoalHierarchyState {
  struct Side {
    double distance;
    std::uint32_t parentEdge;  // upward edge that reached the node, or kSeedFlag | seed slot
    std::uint32_t stamp;       // distance valid in this query
  };
  static constexpr std::uint32_t kSeedFlag = 0x80000000u;
  /// Marks the goal side's local contacts by subgoal id (local-only routes).
  struct GoalContactMark {
    std::uint32_t stamp;
    double cost;
  };
  struct Node {
    Side side[2];  // 0 = from the start, 1 = from the goal
  };
  struct HeapEntry {
    double distance;
    std::uint32_t node;
  };
  /// How a seed of one side (a global node reached straight from the start or goal
  /// connection) was reached: through a local subgoal and a two-level edge, or directly.
  struct Seed {
    std::uint32_t via;      // local subgoal id passed, or none
    std::uint32_t viaEdge;  // two-level edge from via to the node's subgoal
  };
  /// A subgoal directly h-reachable from the start (goal), any level.
  struct Contact {
    std::uint32_t subgoal;
    double cost;
  };
  /// Distance-table search: a global node of one side's frontier, its cheapest cost
  /// from the start (to the goal), how that was reached, and its octile lower bound on
  /// any route through it.
  struct FrontierEntry {
    std::uint32_t node;
    std::uint32_t via;      // local subgoal passed, or none
    std::uint32_t viaEdge;  // two-level edge from via to the node's subgoal
    Cell cell;
    double cost;
    double bound;
  };
  /// Local-only route (no global subgoal): start side contact a, goal side contact b.
  struct LocalRoute {
    double cost;
    std::uint32_t a, b;
  };
  struct ExpandFrame {
    std::uint32_t value;  // upward edge index, or node to emit
    std::uint8_t kind;    // 0 = edge low to high, 1 = edge high to low, 2 = emit node
  };

  /// Starts a query: new stamp (arrays sized once per hierarchy), empty lists.
  void prepare(std::size_t nodeCount, std::size_t subgoalCount) {
    if (nodes.size() != nodeCount || goalContacts.size() != subgoalCount) {
      nodes.assign(nodeCount, Node{});
      goalContacts.assign(subgoalCount, GoalContactMark{0, 0.0});
      stamp = 0;
    }
    if (++stamp == 0) {  // wrapped: clear old stamps once so they cannot alias
      for (Node& node : nodes) node.side[0].stamp = node.side[1].stamp = 0;
      for (GoalContactMark& mark : goalContacts) mark.stamp = 0;
      stamp = 1;
    }
    for (int s = 0; s < 2; ++s) {
      heap[s].clear();
      seeds[s].clear();
      contacts[s].clear();
      frontier[s].clear();
    }
    expanded = 0;
  }

  std::vector<FrontierEntry> frontier[2];
  std::vector<Node> nodes;
  std::vector<GoalContactMark> goalContacts;
  std::vector<HeapEntry> heap[2];
  std::vector<Seed> seeds[2];
  std::vector<Contact> contacts[2];
  std::vector<std::uint32_t> chain;
  std::vector<ExpandFrame> stack;
  std::vector<TwoLevelExpandFrame> twoLevelStack;  // expands the two-level graph's added edges
  TwoLevelQueryWorkspace twoLevel;                 // queries of HierarchySearch::TwoLevel
  TwoLevelQueryState landmarkSearch;               // queries of HierarchySearch::Landmarks
  std::uint32_t stamp = 0;
  std::size_t expanded = 0;
};

/// The query steps of SubgoalHierarchy (a friend of it and of its two-level graph).
/// Searches start after TryDirectPath, with start and goal snapped.
struct SubgoalHierarchyQuery {
  static PathStatus findPathInHierarchy(const SubgoalHierarchy& h, Cell start, Cell goal, SubgoalHierarchyState& ws,
                                        GridPath& out);
  /// Two-level A* with the landmark bound (subgoal_hierarchy_landmarks.cpp).
  static PathStatus findPathWithLandmarks(const SubgoalHierarchy& h, Cell start, Cell goal, SubgoalHierarchyState& ws,
                                          GridPath& out);
  static PathStatus findPathInTable(const SubgoalHierarchy& h, Cell start, Cell goal, SubgoalHierarchyState& ws,
                                    GridPath& out);
  /// Cheapest route from the start contacts to the goal contacts through local subgoals
  /// alone (a == b, or a-b a two-level edge between locals) among those no longer than
  /// bound (cells); cost +inf when none. Marks the goal side's local contacts in ws.
  static SubgoalHierarchyState::LocalRoute bestLocalRoute(const SubgoalHierarchy& h, SubgoalHierarchyState& ws,
                                                          Cell start, Cell goal, double bound);
  static void appendLocalRoute(const SubgoalHierarchy& h, const SubgoalHierarchyState::LocalRoute& route, Cell start,
                               SubgoalHierarchyState& ws, std::vector<Cell>& out);
  /// The waypoints after the start up to a start-side seed node (through its local
  /// subgoal via, if any; the start itself is not repeated), and after a goal-side seed
  /// node on to its via.
  static void appendSeedToStart(const SubgoalHierarchy& h, Cell start, std::uint32_t node, std::uint32_t via,
                                std::uint32_t viaEdge, SubgoalHierarchyState& ws, std::vector<Cell>& out);
  static void appendSeedToGoal(const SubgoalHierarchy& h, std::uint32_t via, std::uint32_t viaEdge,
                               SubgoalHierarchyState& ws, std::vector<Cell>& out);
  static void connect(const SubgoalHierarchy& h, Cell cell, std::uint32_t code, int side, SubgoalHierarchyState& ws);
  static void appendEdge(const SubgoalHierarchy& h, std::uint32_t edge, bool highToLow, SubgoalHierarchyState& ws,
                         std::vector<Cell>& out);
  static void appendTwoLevelEdge(const SubgoalHierarchy& h, std::uint32_t from, std::uint32_t to,
                                 SubgoalHierarchyState& ws, std::vector<Cell>& out);
};

}  // namespace sgrl::detail
