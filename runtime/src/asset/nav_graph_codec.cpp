#include "asset/nav_graph_codec.h"

#include <cmath>
#include <limits>
#include <string>

#include "sgrl/octile.h"
#include "subgoal/subgoal_hierarchy_query.h"

namespace sgrl {
namespace {

using asset::ByteReader;
using asset::ByteWriter;
constexpr std::uint32_t kNone = 0xFFFFFFFFu;
// The hierarchy query tags seeds with this bit in edge indices, so fewer edges fit.
constexpr std::uint64_t kSeedFlag = detail::SubgoalHierarchyState::kSeedFlag;

// Search codes in the SGHI section (independent of the enum's order in the header).
constexpr std::uint32_t kSearchHierarchy = 1;
constexpr std::uint32_t kSearchTwoLevel = 2;
constexpr std::uint32_t kSearchDistanceTable = 3;
constexpr std::uint32_t kSearchLandmarks = 4;  // the arrays of code 2 (all empty), then the landmarks

std::string number(std::uint64_t value) { return std::to_string(value); }

// CSR offsets: offsets.size() == nodes + 1, starting at 0, never decreasing, ending at
// the entry count.
bool checkOffsets(ByteReader& in, const char* field, const std::vector<std::uint32_t>& offsets, std::size_t entries) {
  if (offsets.front() != 0) return in.fail(field, "starts at " + number(offsets.front()) + ", expected 0");
  for (std::size_t i = 1; i < offsets.size(); ++i)
    if (offsets[i] < offsets[i - 1])
      return in.fail(field, "decreases at entry " + number(i) + " (" + number(offsets[i - 1]) + " then " +
                                number(offsets[i]) + "); offsets must never decrease");
  if (offsets.back() != entries)
    return in.fail(field, "ends at " + number(offsets.back()) + " but there are " + number(entries) + " edges");
  return true;
}

bool checkSubgoalCount(ByteReader& in, std::uint32_t stored, const SubgoalClearance& clearance) {
  if (stored != clearance.subgoals().size())
    return in.fail("subgoal_count", number(stored) + " subgoals stored, but the planning grid has " +
                                        number(clearance.subgoals().size()) + " (graph and grid do not match)");
  return true;
}

// Lengths summed in a different order may differ in the last bits; 1e-9 relative is far
// below the smallest length difference of two distinct octile paths.
bool nearlyEqual(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

}  // namespace

void NavGraphCodec::writeSimple(ByteWriter& out, const SubgoalGraph& graph) {
  out.u32(static_cast<std::uint32_t>(graph.subgoalCount()));
  out.array(graph.offsets_);
  out.array(graph.neighbours_);
}

bool NavGraphCodec::readSimple(ByteReader& in, const Grid& planning, SubgoalClearance clearance, SubgoalGraph& out) {
  const std::uint32_t count = in.u32("subgoal_count");
  if (in.failed() || !checkSubgoalCount(in, count, clearance)) return false;
  std::vector<std::uint32_t> offsets, neighbours;
  if (!in.array("offsets", offsets, std::uint64_t{count} + 1) || !in.array("neighbours", neighbours)) return false;
  if (!checkOffsets(in, "offsets", offsets, neighbours.size())) return false;
  for (std::uint32_t id = 0; id < count; ++id)
    for (std::uint32_t e = offsets[id]; e < offsets[id + 1]; ++e)
      if (neighbours[e] >= count || neighbours[e] == id)
        return in.fail("neighbours", "entry " + number(e) + " of subgoal " + number(id) + " is " +
                                         number(neighbours[e]) + ", expected another subgoal id below " +
                                         number(count));
  if (!in.expectEnd()) return false;
  out.grid_ = planning;
  out.clearance_ = std::move(clearance);
  out.offsets_ = std::move(offsets);
  out.neighbours_ = std::move(neighbours);
  return true;
}

void NavGraphCodec::writeTwoLevel(ByteWriter& out, const TwoLevelSubgoalGraph& graph) {
  out.u32(static_cast<std::uint32_t>(graph.subgoalCount()));
  out.array(graph.global_);
  out.array(graph.offsets_);
  out.array(graph.globalEnds_);
  std::vector<std::uint32_t> targets, first, second;
  targets.reserve(graph.edges_.size());
  for (const auto& edge : graph.edges_) targets.push_back(edge.target);
  for (const auto& split : graph.splits_) {
    first.push_back(split.first);
    second.push_back(split.second);
  }
  out.array(targets);
  out.array(first);
  out.array(second);
}

bool NavGraphCodec::readTwoLevel(ByteReader& in, const Grid& planning, SubgoalClearance clearance,
                                 TwoLevelSubgoalGraph& out) {
  const std::uint32_t n = in.u32("subgoal_count");
  if (in.failed() || !checkSubgoalCount(in, n, clearance)) return false;
  std::vector<std::uint8_t> global;
  std::vector<std::uint32_t> offsets, globalEnds, targets, first, second;
  if (!in.array("global", global, n) || !in.array("offsets", offsets, std::uint64_t{n} + 1) ||
      !in.array("global_ends", globalEnds, n) || !in.array("edge_targets", targets))
    return false;
  const std::uint64_t edges = targets.size();
  if (!in.array("split_first", first, edges) || !in.array("split_second", second, edges)) return false;
  if (!in.expectEnd() || !checkOffsets(in, "offsets", offsets, targets.size())) return false;
  if (targets.size() >= kNone) return in.fail("edge_targets", "holds more edges than 32-bit indices address");
  for (std::uint32_t id = 0; id < n; ++id)
    if (global[id] > 1)
      return in.fail("global", "entry " + number(id) + " is " + number(global[id]) + ", expected 0 or 1");

  // Each subgoal's list: global neighbours, then local ones, each group by increasing id
  // (findEdge searches the groups by bisection). The edge records (target and its cell)
  // are filled on the way; the expansion checks below read them, one record per look-up.
  const std::vector<Cell>& cells = clearance.subgoals();
  std::vector<TwoLevelSubgoalGraph::Edge> edgeRecords(targets.size());
  for (std::uint32_t a = 0; a < n; ++a) {
    if (globalEnds[a] < offsets[a] || globalEnds[a] > offsets[a + 1])
      return in.fail("global_ends", "entry " + number(a) + " lies outside the subgoal's edge range");
    for (std::uint32_t e = offsets[a]; e < offsets[a + 1]; ++e) {
      const std::uint32_t b = targets[e];
      const bool wantGlobal = e < globalEnds[a];
      if (b >= n || b == a || (global[b] != 0) != wantGlobal ||
          (e != offsets[a] && e != globalEnds[a] && targets[e - 1] >= b))
        return in.fail("edge_targets", "entry " + number(e) + " (of subgoal " + number(a) + ") is " + number(b) +
                                           ", expected another subgoal id below " + number(n) + " in the sorted " +
                                           (wantGlobal ? "global" : "local") + " group");
      edgeRecords[e] = {b, static_cast<std::uint16_t>(cells[b].x), static_cast<std::uint16_t>(cells[b].y)};
    }
  }
  // An added edge a -> b through v: its halves are the edges a -> v and v -> b, and
  // c(a, v) + c(v, b) = h(a, b). Each half is then at least one cell shorter than the
  // whole, so every expansion ends after at most h(a, b) levels.
  std::vector<TwoLevelSubgoalGraph::Split> splits(targets.size());
  std::size_t globalEdgeCount = 0, addedEdgeCount = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    const Cell here = cells[a];
    for (std::uint32_t e = offsets[a]; e < offsets[a + 1]; ++e) {
      const TwoLevelSubgoalGraph::Edge& edge = edgeRecords[e];
      const std::uint32_t b = edge.target;
      splits[e] = {first[e], second[e]};
      if (global[a] && global[b] && a < b) ++globalEdgeCount;
      if (first[e] == kNone && second[e] == kNone) continue;
      const auto bad = [&] {
        return in.fail("split_first", "the expansion of edge " + number(e) + " (" + number(a) + " -> " + number(b) +
                                          ") does not name two edges a -> v -> b whose lengths add up to h(a, b)");
      };
      if (first[e] < offsets[a] || first[e] >= offsets[a + 1]) return bad();
      const TwoLevelSubgoalGraph::Edge& toMidpoint = edgeRecords[first[e]];
      const std::uint32_t v = toMidpoint.target;
      if (v == b || second[e] < offsets[v] || second[e] >= offsets[v + 1] || edgeRecords[second[e]].target != b)
        return bad();
      const Cell midpoint{toMidpoint.x, toMidpoint.y}, end{edge.x, edge.y};
      if (!nearlyEqual(octileDistance(here, midpoint) + octileDistance(midpoint, end), octileDistance(here, end)))
        return bad();
      if (a < b) ++addedEdgeCount;
    }
  }

  TwoLevelSubgoalGraph& g = out;
  g.grid_ = planning;
  g.cells_ = cells;
  g.clearance_ = std::move(clearance);
  g.globalCount_ = 0;
  for (std::uint8_t flag : global) g.globalCount_ += flag;
  g.global_ = std::move(global);
  g.offsets_ = std::move(offsets);
  g.globalEnds_ = std::move(globalEnds);
  g.edges_ = std::move(edgeRecords);
  g.splits_ = std::move(splits);
  g.globalEdgeCount_ = globalEdgeCount;
  g.addedEdgeCount_ = addedEdgeCount;
  g.serial_ = TwoLevelSubgoalGraph::newSerial();
  return true;
}

void NavGraphCodec::writeHierarchy(ByteWriter& out, const SubgoalHierarchy& h) {
  out.u32(h.search_ == HierarchySearch::Hierarchy       ? kSearchHierarchy
          : h.search_ == HierarchySearch::DistanceTable ? kSearchDistanceTable
          : h.search_ == HierarchySearch::Landmarks     ? kSearchLandmarks
                                                        : kSearchTwoLevel);
  out.array(h.subgoalOfNode_);
  out.array(h.upOffsets_);
  std::vector<std::uint32_t> target, midpoint, first, second;
  std::vector<double> length;
  for (const auto& edge : h.up_) {
    target.push_back(edge.target);
    midpoint.push_back(edge.midpoint);
    first.push_back(edge.first);
    second.push_back(edge.second);
    length.push_back(edge.length);
  }
  out.array(target);
  out.array(midpoint);
  out.array(first);
  out.array(second);
  out.array(length);
  out.array(h.tableDistance_);
  out.array(h.tableFirstSlot_);
  if (h.search_ == HierarchySearch::Landmarks) {
    out.array(h.landmarks_);
    out.array(h.landmarkDistance_);
  }
}

// Landmark rows (subgoal_hierarchy.h): the landmarks are global subgoals, each at distance
// 0 from itself, and across every edge of the two-level graph the distances of its ends
// differ by at most the edge's length (what keeps the A* bound consistent and so the
// answers optimal).
bool NavGraphCodec::checkLandmarks(ByteReader& in, const TwoLevelSubgoalGraph& tl,
                                   const std::vector<std::uint32_t>& landmarks,
                                   const std::vector<std::uint32_t>& distance) {
  const std::size_t n = tl.subgoalCount(), count = landmarks.size();
  if (count < 1 || count > 16) return in.fail("landmarks", "holds " + number(count) + " landmarks, expected 1 to 16");
  if (distance.size() != n * count)
    return in.fail("landmark_distance",
                   "holds " + number(distance.size()) + " entries, expected " + number(n) + " x " + number(count));
  const auto length = [](std::uint32_t packed) { return (packed & 0xFFFFu) + (packed >> 16) * kSqrt2; };
  for (std::size_t l = 0; l < count; ++l) {
    const std::uint32_t id = landmarks[l];
    if (id >= n || !tl.global_[id]) return in.fail("landmarks", "entry " + number(l) + " is not a global subgoal");
    if (distance[id * count + l] != 0)
      return in.fail("landmark_distance", "a landmark is not at distance 0 from itself");
  }
  for (std::size_t u = 0; u < n; ++u)
    for (std::uint32_t e = tl.offsets_[u]; e < tl.offsets_[u + 1]; ++e) {
      const std::size_t v = tl.edges_[e].target;
      const double edgeLength = octileDistance(tl.cells_[u], tl.cells_[v]);
      for (std::size_t l = 0; l < count; ++l) {
        const std::uint32_t a = distance[u * count + l], b = distance[v * count + l];
        if (a != SubgoalHierarchy::kNoLandmarkDistance && b != SubgoalHierarchy::kNoLandmarkDistance &&
            std::abs(length(a) - length(b)) > edgeLength + 1e-9)
          return in.fail("landmark_distance",
                         "differs across the edge " + number(u) + " - " + number(v) + " by more than its length");
      }
    }
  return true;
}

bool NavGraphCodec::readHierarchy(ByteReader& in, TwoLevelSubgoalGraph twoLevel, SubgoalHierarchy& out) {
  const std::uint32_t searchCode = in.u32("search");
  std::vector<std::uint32_t> subgoalOfNode, upOffsets, target, midpoint, first, second;
  std::vector<double> length, tableDistance;
  std::vector<std::uint16_t> tableFirstSlot;
  if (!in.array("subgoal_of_node", subgoalOfNode) || !in.array("up_offsets", upOffsets) ||
      !in.array("up_target", target))
    return false;
  const std::uint64_t ups = target.size();
  if (!in.array("up_midpoint", midpoint, ups) || !in.array("up_first", first, ups) ||
      !in.array("up_second", second, ups) || !in.array("up_length", length, ups) ||
      !in.array("table_distance", tableDistance) || !in.array("table_first_slot", tableFirstSlot, tableDistance.size()))
    return false;
  std::vector<std::uint32_t> landmarks, landmarkDistance;
  if (searchCode == kSearchLandmarks &&
      (!in.array("landmarks", landmarks) || !in.array("landmark_distance", landmarkDistance)))
    return false;
  if (!in.expectEnd()) return false;

  const TwoLevelSubgoalGraph& tl = twoLevel;
  const std::size_t n = tl.subgoalCount();
  const std::size_t nodes = subgoalOfNode.size();
  std::vector<std::uint32_t> nodeOfSubgoal;
  HierarchySearch search = HierarchySearch::TwoLevel;
  if (searchCode == kSearchTwoLevel || searchCode == kSearchLandmarks) {
    if (nodes != 0 || !upOffsets.empty() || ups != 0 || !tableDistance.empty())
      return in.fail("search", "two-level search stores no hierarchy arrays, but some are not empty");
    if (searchCode == kSearchLandmarks) {
      if (!checkLandmarks(in, tl, landmarks, landmarkDistance)) return false;
      search = HierarchySearch::Landmarks;
    }
  } else if (searchCode == kSearchDistanceTable) {
    search = HierarchySearch::DistanceTable;
    // Nodes are the global subgoals in id order.
    nodeOfSubgoal.assign(n, kNone);
    std::vector<std::uint32_t> expected;
    for (std::uint32_t id = 0; id < n; ++id)
      if (tl.global_[id]) {
        nodeOfSubgoal[id] = static_cast<std::uint32_t>(expected.size());
        expected.push_back(id);
      }
    if (subgoalOfNode != expected)
      return in.fail("subgoal_of_node",
                     "is not the list of global subgoals in id order (graph and table do not match)");
    if (nodes >= SubgoalHierarchy::kNoSlot || tableDistance.size() != nodes * nodes)
      return in.fail("table_distance", "holds " + number(tableDistance.size()) + " entries, expected " + number(nodes) +
                                           " x " + number(nodes));
    if (!upOffsets.empty() || ups != 0) return in.fail("up_offsets", "a distance table stores no upward edges");
    // Following first edges from u toward t must reach t: each step lowers the table's
    // distance by the step's length (at least one cell), so it ends.
    for (std::size_t u = 0; u < nodes; ++u) {
      const std::uint32_t id = subgoalOfNode[u];
      const std::uint32_t slots = tl.globalEnds_[id] - tl.offsets_[id];
      const double* row = tableDistance.data() + u * nodes;
      const std::uint16_t* slotRow = tableFirstSlot.data() + u * nodes;
      for (std::size_t t = 0; t < nodes; ++t) {
        const double d = row[t];
        const std::uint16_t slot = slotRow[t];
        const auto bad = [&](const char* field, const char* problem) {
          return in.fail(field, "entry (" + number(u) + ", " + number(t) + ") " + problem);
        };
        if (u == t) {
          if (d != 0.0 || slot != SubgoalHierarchy::kNoSlot)
            return bad("table_distance", "must be 0 with no first edge");
          continue;
        }
        if (std::isnan(d) || d < 1.0) return bad("table_distance", "is not a length of at least 1 cell");
        if (std::isinf(d)) {
          if (slot != SubgoalHierarchy::kNoSlot) return bad("table_first_slot", "names an edge but no route exists");
          continue;
        }
        if (slot >= slots) return bad("table_first_slot", "is not one of the subgoal's global edges");
        const std::uint32_t next = nodeOfSubgoal[tl.edges_[tl.offsets_[id] + slot].target];
        if (!(tableDistance[next * nodes + t] <= d - 0.5))
          return bad("table_first_slot", "does not lead closer to the target");
      }
    }
  } else if (searchCode == kSearchHierarchy) {
    search = HierarchySearch::Hierarchy;
    if (nodes != tl.globalSubgoalCount())
      return in.fail("subgoal_of_node", "holds " + number(nodes) + " nodes, expected one per global subgoal (" +
                                            number(tl.globalSubgoalCount()) + ")");
    nodeOfSubgoal.assign(n, kNone);
    for (std::uint32_t node = 0; node < nodes; ++node) {
      const std::uint32_t id = subgoalOfNode[node];
      if (id >= n || !tl.global_[id] || nodeOfSubgoal[id] != kNone)
        return in.fail("subgoal_of_node", "entry " + number(node) + " is not a global subgoal listed once");
      nodeOfSubgoal[id] = node;
    }
    if (upOffsets.size() != nodes + 1) return in.fail("up_offsets", "needs one entry per node plus one");
    if (ups >= kSeedFlag) return in.fail("up_target", "holds too many edges");
    if (!checkOffsets(in, "up_offsets", upOffsets, ups)) return false;
    // An upward edge low -> high: high ranks above low. An original edge names the
    // two-level edge between the two subgoals; a shortcut names a midpoint ranked below
    // both ends and two upward edges of that midpoint, to low and to high, whose lengths
    // add up to its own. Expanding a shortcut therefore descends in rank and ends.
    for (std::uint32_t low = 0; low < nodes; ++low)
      for (std::uint32_t e = upOffsets[low]; e < upOffsets[low + 1]; ++e) {
        const std::uint32_t high = target[e];
        const auto bad = [&](const char* field, const char* problem) {
          return in.fail(field,
                         "upward edge " + number(e) + " (node " + number(low) + " -> " + number(high) + ") " + problem);
        };
        if (high >= nodes || high <= low) return bad("up_target", "must lead to a higher-ranked node");
        if (!std::isfinite(length[e]) || length[e] < 1.0) return bad("up_length", "is not a length of at least 1 cell");
        const Cell lowCell = tl.cells_[subgoalOfNode[low]], highCell = tl.cells_[subgoalOfNode[high]];
        if (midpoint[e] == kNone) {
          const std::uint32_t from = subgoalOfNode[low];
          if (first[e] < tl.offsets_[from] || first[e] >= tl.offsets_[from + 1] ||
              tl.edges_[first[e]].target != subgoalOfNode[high] || second[e] != kNone)
            return bad("up_first", "does not name the two-level edge between its ends");
          if (!nearlyEqual(length[e], octileDistance(lowCell, highCell)))
            return bad("up_length", "differs from the octile distance of its ends");
          continue;
        }
        const std::uint32_t m = midpoint[e];
        if (m >= low) return bad("up_midpoint", "must be ranked below both ends");
        const auto halfOk = [&](std::uint32_t half, std::uint32_t end) {
          return half >= upOffsets[m] && half < upOffsets[m + 1] && target[half] == end;
        };
        if (!halfOk(first[e], low) || !halfOk(second[e], high))
          return bad("up_first", "does not name the midpoint's edges to both ends");
        if (!nearlyEqual(length[e], length[first[e]] + length[second[e]]))
          return bad("up_length", "differs from the sum of its halves");
      }
    if (!tableDistance.empty()) return in.fail("table_distance", "a contraction hierarchy stores no distance table");
  } else {
    return in.fail("search", "is " + number(searchCode) +
                                 ", expected 1 (hierarchy), 2 (two-level), 3 (distance table) or 4 (landmarks)");
  }

  SubgoalHierarchy& h = out;
  h.twoLevel_ = std::move(twoLevel);
  h.search_ = search;
  h.nodeOfSubgoal_ = std::move(nodeOfSubgoal);
  h.subgoalOfNode_ = std::move(subgoalOfNode);
  h.upOffsets_ = std::move(upOffsets);
  h.up_.resize(ups);
  h.lowEnd_.resize(ups);
  h.shortcutCount_ = 0;
  for (std::uint32_t low = 0; low + 1 < h.upOffsets_.size(); ++low)
    for (std::uint32_t e = h.upOffsets_[low]; e < h.upOffsets_[low + 1]; ++e) {
      h.up_[e] = {target[e], midpoint[e], first[e], second[e], length[e]};
      h.lowEnd_[e] = low;
      if (midpoint[e] != kNone) ++h.shortcutCount_;
    }
  h.tableDistance_ = std::move(tableDistance);
  h.tableFirstSlot_ = std::move(tableFirstSlot);
  h.landmarkCount_ = static_cast<int>(landmarks.size());
  h.landmarks_ = std::move(landmarks);
  h.landmarkDistance_ = std::move(landmarkDistance);
  return true;
}

}  // namespace sgrl
