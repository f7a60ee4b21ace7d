#pragma once
// NavWorld: NPC agents on a baked level, stepped in a game loop (paper Figure 5 per agent,
// docs/conventions.md section 7.7; the game-loop rules are docs/nav-world.md's).
//
// A world is made from a loaded NavAsset and a NavWorldDef. It owns the Box2D scene of the
// level (map geometry, run-time obstacles, one circle body per agent), the agents and the
// obstacles. Each agent:
//   * gets a goal with setGoal: the subgoal query runs at once (microseconds), so the
//     returned status is already Moving or Unreachable; no "path pending" frames;
//   * is driven along its subgoal sequence by the asset's SA and OA policies: every
//     decision interval (0.5 s) its six range sensors choose OA (S_min < D_sa) or SA, and
//     the chosen action is held, one fixed step (0.1 s) at a time;
//   * never overlaps anything: a fixed step whose move would overlap the map, an
//     obstacle or another agent is not taken; the agent stays at its last free pose, a
//     BlockedMove event is sent, and it decides again at the next fixed step (a game
//     cannot end a run at a collision, as the paper's experiments do).
//
// Stepping: step(frameSeconds) takes any frame time. Time is accumulated in whole
// nanoseconds and spent in fixed steps of NavWorldDef::fixedStepSeconds, at most
// maxFixedStepsPerCall per call (the rest is dropped and reported, never crammed into
// one long frame). Within a fixed step, every deciding agent first reads a scene that
// nothing writes, then agents move one after the other in slot order. The same total
// time therefore gives the same trajectories, bit for bit, whatever the frame times
// (60 Hz, 144 Hz, jittery).
//
// Handles: AgentId and ObstacleId are values (slot index + 1, generation, world tag);
// all-zero is null. A null, removed or other world's handle is detected in every build
// and answered with a StaleHandle error (or false from isValid), never a crash.
// Generations and tags are 16-bit: a handle kept across 65,535 reuses of its slot, or
// across 65,535 worlds, could alias.
//
// Events: after each step(), events() holds what happened in it, in order (PathNotFound
// and an at-once GoalReached of setGoal come with the next step, unless the agent is
// removed or given another goal first); movedAgents()
// the agents whose pose changed (to sync renderers from one array). Both spans are valid
// until the next call of step() or of any function that changes the world.
//
// Threading: one world is used from one thread at a time (no call may overlap another on
// the same world); separate worlds are independent, and NavAsset path queries are const
// and may run in parallel. NavWorldDef::decisionWorkers > 1 makes step() share its
// decision phase with threads the world owns; they are internal (they run only inside
// step(), touch nothing of the host's, and are joined when the world is destroyed), so
// the host's rules stay the same. A NavWorld stays movable.
// Deterministic: the same asset, calls and frame times give the same results bit for bit,
// for any decisionWorkers.
//
// Example (samples/hello_world.cpp is the whole program):
//     auto asset = std::make_shared<const sgrl::NavAsset>(std::move(*sgrl::NavAsset::loadFile("office.nav")));
//     sgrl::Result<sgrl::NavWorld> world = sgrl::NavWorld::create(asset);
//     sgrl::AgentDef def;
//     def.pose = {3.5, 3.5, 0.0};
//     sgrl::AgentId npc = *world->addAgent(def);
//     (void)world->setGoal(npc, {46.5, 46.5});
//     while (world->agent(npc)->status == sgrl::AgentStatus::Moving) (void)world->step(1.0 / 60.0);

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "sgrl/action.h"
#include "sgrl/grid.h"
#include "sgrl/grid_path.h"
#include "sgrl/mdp.h"
#include "sgrl/nav_asset.h"
#include "sgrl/physics_scene.h"
#include "sgrl/result.h"
#include "sgrl/robot.h"
#include "sgrl/sensors.h"
#include "sgrl/span.h"

namespace sgrl {

namespace detail {
struct NavWorldState;
}

/// Handle of an agent. Zero is null.
struct AgentId {
  std::uint32_t index1 = 0;      ///< slot index + 1; 0 = null
  std::uint16_t generation = 0;  ///< bumped each time the slot is reused
  std::uint16_t world = 0;       ///< tag of the world that made it (never 0 for a live handle)
  bool isNull() const { return index1 == 0; }
  explicit operator bool() const { return !isNull(); }
  friend constexpr bool operator==(const AgentId& a, const AgentId& b) {
    return a.index1 == b.index1 && a.generation == b.generation && a.world == b.world;
  }
  friend constexpr bool operator!=(const AgentId& a, const AgentId& b) { return !(a == b); }
};

/// Handle of a run-time obstacle. Zero is null. A separate type from AgentId, so that
/// one cannot be passed for the other.
struct ObstacleId {
  std::uint32_t index1 = 0;      ///< slot index + 1; 0 = null
  std::uint16_t generation = 0;  ///< bumped each time the slot is reused
  std::uint16_t world = 0;       ///< tag of the world that made it
  bool isNull() const { return index1 == 0; }
  explicit operator bool() const { return !isNull(); }
  friend constexpr bool operator==(const ObstacleId& a, const ObstacleId& b) {
    return a.index1 == b.index1 && a.generation == b.generation && a.world == b.world;
  }
  friend constexpr bool operator!=(const ObstacleId& a, const ObstacleId& b) { return !(a == b); }
};

/// Settings of a world (a plain "Def": every field has its default).
struct NavWorldDef {
  /// Length of one fixed step, seconds; > 0 and at most the agents' decision interval.
  /// Agents move and are checked for overlap once per fixed step (0.1 s, conventions 5).
  double fixedStepSeconds = 0.1;
  /// Most fixed steps one step() call runs; >= 1. Frame time beyond them is dropped and
  /// reported in NavStepInfo::droppedSeconds (a long frame never scatters agents).
  int maxFixedStepsPerCall = 5;
  /// How far setGoal moves a blocked start or goal cell to a free one (conventions 4.3),
  /// cells; 0 to 64.
  int snapRadius = kDefaultSnapRadius;
  /// Threads that run the decision phase (every due agent's sensors and policy), the
  /// calling thread included; 1 to kMaxDecisionWorkers (64). Default 1: step() runs on the calling thread alone
  /// and the world starts no thread. With n > 1, create() starts n - 1 threads that the
  /// world owns: they sleep between fixed steps and are joined when the world is
  /// destroyed. Results are the same bits for any count (decisions read a scene nothing
  /// writes meanwhile and each writes only its own agent; moves stay sequential).
  int decisionWorkers = 1;
  /// Spreads the agents' decisions evenly over the fixed steps of a decision interval, so
  /// that a crowd whose goals were set at once does not decide all in the same steps
  /// (about 1/5 of the agents per fixed step instead of all of them every 5th step).
  /// An agent still decides at once after setGoal, teleport, a re-plan or a blocked
  /// move; its following decisions fall on the fixed steps whose number is its slot
  /// index modulo the steps of its decision interval, so the action chosen first is held
  /// 1 to 5 fixed steps instead of 5, and every later one exactly 5. Fixed step numbers
  /// and slot indices only: still independent of frame times. Default off: the paper
  /// holds every action for the whole decision interval (0.5 s), and existing
  /// trajectories stay as they were; turn it on for crowds.
  bool staggerDecisions = false;
  /// The most decisionWorkers accepted.
  static constexpr int kMaxDecisionWorkers = 64;
  /// Ok, or an error naming the bad field, its value and its limits.
  Status validate() const;
};

/// Settings of one agent (a plain "Def").
struct AgentDef {
  /// Start pose: world units (conventions 1), heading in radians CCW from +x.
  RobotPose pose{};
  /// Kinematics, collision radius and decision timing (conventions 5). The decision
  /// interval must be a whole number of the world's fixed steps (5 x 0.1 s by default).
  /// integrationStep is not used: agents move and are checked once per world fixed step.
  /// The radius should not exceed the asset's alert robot radius, for which its
  /// planning grid was made (a larger agent may find its plans too narrow).
  RobotSettings robot{};
  /// D_sa and the subgoal tolerances (1.5 intermediate, 0.5 final; world units).
  ArbitrationSettings arbitration{};
  /// False: the SA policy alone drives the agent (the paper's "SA only" baseline).
  bool useObstacleAvoidance = true;
  /// Seconds without progress after which the agent counts as stuck; finite, > 0.
  /// Progress is either of: getting at least kProgressDistance closer to the current
  /// subgoal than it has been since it started on it, or getting more than stuckRadius
  /// away from where it was at its last progress. The second lets an agent that drives
  /// round an unplanned obstacle (moving, but not closer for a while) go on.
  double stuckSeconds = 10.0;
  /// World units; finite, > 0. An agent that stays within this distance of one place
  /// for stuckSeconds without getting closer is stuck: pushing at a wall, jammed, or
  /// circling (the default 1.25 exceeds the 1.0 diameter of the circle the default robot
  /// drives when it turns at full speed, so endless circles count as stuck).
  double stuckRadius = 1.25;
  /// When stuck: plan again from where the agent is, once (a Replanned event); stuck
  /// again without reaching a subgoal meanwhile: status Stuck and a Stuck event. False:
  /// stuck at once, as in the paper, which never re-plans. After the re-plan the agent
  /// first turns on the spot, tracks at 0.5 rad/s in opposite directions, until it faces
  /// its current subgoal (AgentState::turningInPlace), then decides again: every action
  /// drives forward, so a jammed agent may have none free, and one circling its subgoal
  /// has it inside its turning circle.
  bool replanWhenStuck = true;
  /// World units; finite. 0 (the default): the agent drives through the plan's own
  /// subgoals, the corners of a shortest path, as in the paper. Otherwise each
  /// intermediate subgoal is moved this far to the right of the direction of travel
  /// (negative: to the left), where the moved point and the legs to and from it cross
  /// only free cells of the planning grid (else it stays). Agents crossing each other on
  /// shared corridors then keep to separate lanes, as traffic does, instead of meeting
  /// head-on on the one shortest line. A crowd knob (docs/nav-world-results.md).
  double laneOffset = 0.0;
  /// False (the default): the agent drives through every subgoal of the plan, the
  /// corners of a shortest grid path, as in the paper. True: a subgoal the agent can skip,
  /// going straight from the one before (or from its start) to a later one over free
  /// cells of the planning grid only, is dropped from the plan (AgentState::subgoals and
  /// the GoalPlan count show the result). On maps made from laser scans, whose ragged walls
  /// put a corner every few cells, the plan then has a few long legs instead of many
  /// jogs, each of which makes the agent turn (docs/real-scale.md). The free cells keep
  /// the agent's clearance, so the straight legs keep it too; the path is no longer.
  /// While driving, before each decision, the agent also passes its current subgoal when
  /// a later one is in straight sight from where it is over free cells (a SubgoalReached
  /// event each), so it aims at the farthest subgoal it can drive straight to.
  bool straightenPlan = false;
  /// False (the default): the SA policy chooses every action, as in the paper. True: the
  /// course rule adjusts SA's choice (never OA's). A turn becomes Forward when driving
  /// straight on already passes the current subgoal within 0.9 of its tolerance
  /// (intermediate or final) over free cells of the planning grid; a Forward right after
  /// an SA turn stays that turn while the straight course misses by more and one more
  /// decision of the turn brings it nearer the subgoal. The policy corrects its heading in
  /// arcs of a quarter radian: without the rule it stops turning short of the course and
  /// corrects again later, and corrects a course that would already pass, two action
  /// changes each time (docs/real-scale.md).
  bool holdCourse = false;
  /// False (the default): the paper's agent, which meets a wall only when a move would
  /// overlap it (a BlockedMove). True: before each decision's action is taken, its whole
  /// move over the coming decision interval is checked against the scene with the disk
  /// grown by lookAheadMargin; when it would touch something, the agent takes the
  /// policy's best other action whose move is clear, and with none it turns on the spot
  /// towards its current subgoal (AgentState::turningInPlace, counted as a decision and
  /// an action change). A robot in corridors a few of its widths across needs it
  /// (docs/real-scale.md). Agents that move later in the same step are not foreseen.
  bool lookAhead = false;
  /// World units, finite, >= 0: the clearance lookAhead keeps; ignored while the agent is
  /// already closer than that to something (its move is then checked with the bare disk).
  double lookAheadMargin = 0.05;
  /// Handed back in every event of this agent.
  std::uint64_t userData = 0;

  /// World units of approach towards the current subgoal that count as progress.
  static constexpr double kProgressDistance = 0.1;
};

/// The agent options for levels whose corridors and doors are a few agent widths across:
/// a robot of 0.3 m in a building baked in metres, an NPC of a third of a tile in a
/// tilemap (docs/real-scale.md has the measurements). AgentDef{} with lookAhead on (margin
/// 0), straightenPlan and holdCourse on, HandOverRule::BlockedWay and subgoalTolerance 0.5. AgentDef{}
/// itself stays the paper's agent, which needs corridors many of its widths across.
/// `sgrl run --agent tight` drives with these.
AgentDef tightSpacesAgentDef();

enum class AgentStatus : std::uint8_t {
  Idle,         ///< no goal
  Moving,       ///< following its plan
  Arrived,      ///< within the final tolerance of its goal
  Unreachable,  ///< setGoal found no path (start or goal blocked beyond the snap radius, or not connected)
  Stuck,        ///< no progress for AgentDef::stuckSeconds (see there), after the one re-plan (if allowed); stopped
};

/// "idle", "moving", "arrived", "unreachable", "stuck".
const char* agentStatusName(AgentStatus status);

/// What setGoal planned.
struct GoalPlan {
  AgentStatus status = AgentStatus::Unreachable;    ///< Moving, Arrived (already there) or Unreachable
  PathStatus pathStatus = PathStatus::Unreachable;  ///< the subgoal query's answer
  Vec2 goal{};                   ///< the goal the agent drives to (the cell centre it snapped to, if it did)
  bool startSnapped = false;     ///< the agent's cell was blocked on the planning grid and was moved
  bool goalSnapped = false;      ///< the goal's cell was blocked on the planning grid and was moved
  std::size_t subgoalCount = 0;  ///< waypoints after the start, the goal included
  double pathLength = 0.0;       ///< of the subgoal sequence from the agent's pose, world units
};

/// An agent, read by value.
struct AgentState {
  RobotPose pose{};              ///< now
  RobotPose previousPose{};      ///< before the last fixed step (for interpolation with NavStepInfo::alpha)
  Twist velocity{};              ///< of the action being held (zero when not moving)
  std::optional<Action> action;  ///< the action being held (none before the first decision)
  MdpKind mdp = MdpKind::SubgoalApproaching;  ///< which policy chose it
  AgentStatus status = AgentStatus::Idle;
  std::vector<Vec2> subgoals;         ///< the plan: world points, the last one is the goal
  std::size_t subgoalIndex = 0;       ///< the subgoal being approached (== subgoals.size() once arrived)
  double remainingDistance = 0.0;     ///< straight to the current subgoal, then along the plan; world units
  std::size_t decisions = 0;          ///< decisions taken since the goal was set
  std::size_t actionChanges = 0;      ///< decisions whose action differed from the one before
  std::size_t avoidingDecisions = 0;  ///< decisions the OA policy took (S_min < D_sa), since setGoal
  std::size_t blockedMoves = 0;       ///< fixed steps refused since the goal was set
  std::size_t replans = 0;            ///< plans made again because the agent was stuck, since setGoal
  bool turningInPlace =
      false;  ///< turning on the spot after a stuck re-plan (AgentDef::replanWhenStuck): no action held
  std::uint64_t userData = 0;
};

enum class NavEventKind : std::uint8_t {
  SubgoalReached,  ///< an intermediate subgoal was passed (subgoalIndex = its index)
  GoalReached,     ///< the final goal was reached; exactly once per setGoal
  PathNotFound,    ///< setGoal found no path (sent with the next step's events)
  BlockedMove,     ///< a fixed step's move would have overlapped something and was not taken
  Replanned,       ///< the agent was stuck and planned again from where it is
  Stuck,           ///< the agent was stuck (again) and stopped: status Stuck
};

/// How a run-time obstacle enters planning.
enum class ObstaclePlanning : std::uint8_t {
  /// The sensors see it; plans do not know it. Agents avoid it with the OA policy, as in
  /// the paper's Figure 7 (which never re-plans). The default.
  SensedOnly,
  /// Also written into the world's distance map, alert areas, planning grid and subgoal
  /// graph by local repair, so that plans made afterwards (setGoal, teleport, the re-plan
  /// of a stuck agent) go around it. Plans already made are kept. Moving it moves its
  /// cells; removing it restores planning exactly. Cells count as covered when the shape
  /// overlaps them with positive area. The first such obstacle costs one build of a
  /// repairable subgoal graph (about a graph bake); later ones a local repair each.
  Repair,
};

/// "subgoal reached", "goal reached", "path not found", "blocked move", "replanned", "stuck".
const char* navEventKindName(NavEventKind kind);

struct NavEvent {
  NavEventKind kind = NavEventKind::GoalReached;
  AgentId agent{};
  std::uint64_t userData = 0;
  std::size_t subgoalIndex = 0;  ///< SubgoalReached: the subgoal passed
  /// BlockedMove: what the refused move would have overlapped.
  BodyKind blockedBy = BodyKind::Map;
};

/// What one step() call did.
struct NavStepInfo {
  int fixedSteps = 0;           ///< fixed steps run by this call
  double droppedSeconds = 0.0;  ///< frame time dropped because of maxFixedStepsPerCall
  /// Fraction of a fixed step left in the accumulator, [0, 1): draw an agent at
  /// previousPose + alpha * (pose - previousPose) for smooth motion between steps.
  double alpha = 0.0;
};

class NavWorld {
 public:
  /// A world on asset (shared: the world keeps it alive). BadArgument errors: null
  /// asset, def.validate(), or asset policies that do not fit the sensors.
  static Result<NavWorld> create(std::shared_ptr<const NavAsset> asset, const NavWorldDef& def = {});

  ~NavWorld();
  NavWorld(NavWorld&&) noexcept;
  NavWorld& operator=(NavWorld&&) noexcept;
  NavWorld(const NavWorld&) = delete;
  NavWorld& operator=(const NavWorld&) = delete;

  const NavAsset& asset() const;
  const NavWorldDef& def() const;
  /// The Box2D scene: map geometry, obstacles and one circle per agent (read-only).
  const PhysicsScene& scene() const;
  /// The range sensors every agent decides with (D_max taken from the asset's OA policy).
  /// sensors().read(scene(), agent(id)->pose) gives the readings that agent sees there
  /// (its own disk contains the ray origin, so the rays never see it): for debug views.
  const RangeSensors& sensors() const;

  // --- agents ------------------------------------------------------------------
  /// Adds an idle agent. Errors: invalid settings (naming the field), a centre outside
  /// the map, or a pose whose disk overlaps the map, an obstacle or another agent
  /// (naming which).
  Result<AgentId> addAgent(const AgentDef& def);
  /// Removes the agent; its handle (and copies) become stale. StaleHandle error if it
  /// already is.
  Status removeAgent(AgentId agent);
  bool isValid(AgentId agent) const;
  std::size_t agentCount() const;

  /// Plans from the agent's pose to goal (world units) on the asset's subgoal graph and
  /// starts moving. A start or goal cell blocked on the planning grid snaps to the
  /// nearest free cell within the snap radius; the plan says so. Unreachable: the agent
  /// stays where it is and a PathNotFound event follows with the next step.
  Result<GoalPlan> setGoal(AgentId agent, Vec2 goal);
  /// Stops the agent where it is; status Idle.
  Status clearGoal(AgentId agent);
  /// Moves the agent to pose at once (no motion between), keeping its handle and goal;
  /// with a goal it plans again from the new pose. Error if the disk would overlap
  /// something there (naming what).
  Result<AgentStatus> teleport(AgentId agent, RobotPose pose);
  /// The agent now, by value.
  Result<AgentState> agent(AgentId agent) const;

  // --- obstacles ---------------------------------------------------------------------
  /// A run-time obstacle that every agent's sensors see from its next decision on.
  /// Agents keep their plans (paper Figure 7); with ObstaclePlanning::Repair later plans
  /// go around it. Errors: bad shape or placement, or an obstacle that would overlap an
  /// agent (nothing is added then).
  Result<ObstacleId> addObstacle(const ObstacleShape& shape, Placement placement,
                                 ObstaclePlanning planning = ObstaclePlanning::SensedOnly);
  /// Teleports the obstacle. Errors: stale handle, bad placement, or a place where it
  /// would overlap an agent (it stays where it was then).
  Status moveObstacle(ObstacleId obstacle, Placement placement);
  Status removeObstacle(ObstacleId obstacle);
  bool isValid(ObstacleId obstacle) const;
  std::size_t obstacleCount() const;
  /// The grid plans are made on now: the asset's planning grid, with the cells of
  /// ObstaclePlanning::Repair obstacles and their alert areas blocked.
  const Grid& planningGrid() const;

  // --- stepping ------------------------------------------------------------------------
  /// Advances the world by frameSeconds (finite, >= 0). BadArgument otherwise.
  Result<NavStepInfo> step(double frameSeconds);
  /// The events of the last step(), in order. Valid until the world changes.
  Span<const NavEvent> events() const;
  /// The agents whose pose changed in the last step(), in slot order. Valid until the
  /// world changes.
  Span<const AgentId> movedAgents() const;
  /// Simulated time so far: fixed steps run x fixedStepSeconds.
  double simulatedSeconds() const;

 private:
  explicit NavWorld(std::unique_ptr<detail::NavWorldState> state);
  std::unique_ptr<detail::NavWorldState> state_;
};

}  // namespace sgrl
