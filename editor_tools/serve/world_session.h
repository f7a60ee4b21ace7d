#pragma once
// The world `sgrl serve` shows: one NavWorld on the level, the NPCs and boxes the page
// placed, stepped in real time at the world's fixed step (0.1 s) times the chosen speed.
// Viewer ids (1, 2, ...; never reused) name agents and boxes in requests; every request's
// values are checked (request_fields.h) and refused with an error that names the field,
// never passed on unchecked. Caps on agents and boxes keep one page from slowing the
// server down. Not thread-safe: the server holds one lock round every call.
//
// The state the page polls is compact: per agent one row (id, x, y, heading, status,
// policy), and only what changed since the revision the page last saw of the plans and
// trails. Recording keeps one row per agent per fixed step for the HTML replay.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "serve/request_fields.h"
#include "sgrl/nav_asset.h"
#include "sgrl/nav_world.h"
#include "sgrl/result.h"

namespace sgrl::serve {

struct RandomRoute {
  Vec2 from{};
  Vec2 to{};
};

struct SessionSettings {
  /// The template of every NPC (its pose is set where it is placed): `--agent paper|tight`.
  AgentDef agent;
  int maxAgents = 500;     ///< most NPCs in the world at once, 1 to 10,000 (--max-agents)
  int maxObstacles = 200;  ///< most boxes at once, 0 to 10,000 (--max-obstacles)
  /// Seeded start and goal for "spawn N": plannable cells joined by a path.
  std::function<Result<RandomRoute>()> drawRoute;
  std::string levelName;  ///< shown on the page
};

/// Speeds the page may pick (x real time): 0.25 to 8.
inline constexpr double kMinSpeed = 0.25;
inline constexpr double kMaxSpeed = 8.0;

class WorldSession {
 public:
  static Result<WorldSession> create(std::shared_ptr<const NavAsset> asset, SessionSettings settings);

  const MapBounds& bounds() const { return bounds_; }

  // --- requests: each returns the JSON answer, or an error for a 4xx ------------------
  /// {"x","y"}: a new idle NPC there, heading +x. {"id": n}.
  Result<nlohmann::json> addAgent(const nlohmann::json& request);
  /// {"id","x","y"}: plans and starts moving. The GoalPlan as JSON.
  Result<nlohmann::json> setGoal(const nlohmann::json& request);
  /// {"id"}.
  Result<nlohmann::json> removeAgent(const nlohmann::json& request);
  /// {"count"}: NPCs with seeded random starts and goals. {"added": n}.
  Result<nlohmann::json> spawn(const nlohmann::json& request);
  /// {"x","y","w","h"}: a box centred there, w x h world units; written into planning when
  /// repair is on. {"id": n}.
  Result<nlohmann::json> addBox(const nlohmann::json& request);
  /// {"id","x","y"}.
  Result<nlohmann::json> moveBox(const nlohmann::json& request);
  /// {"id"}.
  Result<nlohmann::json> removeBox(const nlohmann::json& request);
  /// Any of {"playing": bool, "speed": 0.25..8, "repair": bool, "step": true, "clear": true}.
  Result<nlohmann::json> control(const nlohmann::json& request);
  /// {"on": bool}: starts (afresh) or stops recording.
  Result<nlohmann::json> record(const nlohmann::json& request);

  // --- reading --------------------------------------------------------------------------
  /// The level for the page: grid, distances, planning cells, subgoals, edges.
  nlohmann::json level() const;
  /// Agents, boxes, the plans and trail points newer than revision `since`, and the
  /// details of NPC `selected` (0: none).
  nlohmann::json state(std::uint64_t since, std::int64_t selected) const;
  /// The recorded run as replay data (replay.h), or an error when nothing was recorded.
  Result<nlohmann::json> replay() const;

  // --- time ------------------------------------------------------------------------------
  /// Runs the fixed steps that wallSeconds of real time at the current speed make (none
  /// while paused; at most 80 per call, the rest dropped so a stall never bursts).
  Status advance(double wallSeconds);

 private:
  struct Npc {
    AgentId handle;
    double travelled = 0.0;  ///< world units driven since its goal was set
    double ssgLength = 0.0;  ///< GoalPlan::pathLength of its last goal
    std::uint64_t planRevision = 0;
    std::size_t replansSeen = 0;
    std::vector<double> trail;                 ///< x, y pairs, one per pose that moved
    std::vector<std::uint64_t> trailRevision;  ///< the revision of each trail point
  };
  struct Box {
    ObstacleId handle;
    Vec2 centre{};
    Vec2 half{};
    bool repair = false;
  };

  WorldSession(std::shared_ptr<const NavAsset> asset, NavWorld world, SessionSettings settings);
  Result<Npc*> findNpc(const nlohmann::json& request);
  Result<Box*> findBox(const nlohmann::json& request);
  Status stepOnce();
  void appendTrail(Npc& npc, const RobotPose& pose) const;
  void recordFrame();
  nlohmann::json agentRows() const;
  nlohmann::json boxRows() const;
  nlohmann::json selectedDetails(const Npc& npc, std::int64_t id) const;
  nlohmann::json planJson(const Npc& npc) const;

  std::shared_ptr<const NavAsset> asset_;
  NavWorld world_;
  SessionSettings settings_;
  MapBounds bounds_;
  std::map<std::int64_t, Npc> npcs_;  // ordered: rows in id order
  std::map<std::int64_t, Box> boxes_;
  std::int64_t nextId_ = 1;
  std::uint64_t revision_ = 1;  ///< bumped by every change and every fixed step
  std::uint64_t planningRevision_ = 1;
  bool playing_ = true;
  bool repair_ = true;
  double speed_ = 1.0;
  std::int64_t pendingNanoseconds_ = 0;  ///< simulated time not yet stepped
  bool recording_ = false;
  nlohmann::json recordedFrames_ = nlohmann::json::array();
  std::size_t recordedRows_ = 0;
  std::map<std::int64_t, std::uint64_t> recordedPlanRevision_;
};

}  // namespace sgrl::serve
