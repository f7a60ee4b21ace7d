#pragma once
// The common start and the direct answer of every grid path query (grid A*, the subgoal
// graphs). Not API: callers of the library see only their results in GridPath.

#include "sgrl/grid.h"
#include "sgrl/grid_path.h"

namespace sgrl {

/// The common start of every path query: resets out, then snaps start and goal
/// (snapToFreeCell with snapRadius, negative = 0) into out.start / out.goal.
/// Returns false with out.status = StartBlocked or GoalBlocked when one cannot be
/// snapped; true when the search should go on from out.start to out.goal.
bool beginPathQuery(const Grid& grid, Cell start, Cell goal, int snapRadius, GridPath& out);

/// Answers a query whose snapped start and goal are directly h-reachable: waypoints
/// [start, goal] ([start] when they are equal), their octile length, status Found.
PathStatus setDirectPath(GridPath& out);

}  // namespace sgrl
