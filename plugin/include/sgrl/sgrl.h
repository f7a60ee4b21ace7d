/* sgrl C ABI: plain C99, usable from C, C#, Python (ctypes), Lua and engine plugins.
 *
 * Every call that can fail returns an sgrl_status (0 is SGRL_OK) and sets this thread's
 * message for sgrl_last_error(): "" after success, else one line naming the call, what
 * was wrong and the fix. No call throws, aborts or crashes on a bad argument (NULL
 * pointer, NaN, stale handle, unfilled def, short buffer); only a pointer to freed or
 * foreign memory (a destroyed world) is beyond checking. The four calls that cannot fail
 * (sgrl_version, sgrl_abi_version, sgrl_status_string, sgrl_last_error) return their
 * value directly. Strings returned are owned by the library: sgrl_version's and
 * sgrl_status_string's are static, sgrl_last_error's stays valid until the next sgrl_
 * call on the same thread.
 *
 * Units: world units (the level's; a cell is its cell size) and radians counter-clockwise
 * from +x; seconds for time. Threading: one world is used from one thread at a time;
 * separate worlds are independent. The full reference is docs/c-api.md. */
#ifndef SGRL_SGRL_H
#define SGRL_SGRL_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#if defined(SGRL_PLUGIN_BUILDING)
#define SGRL_API __declspec(dllexport)
#else
#define SGRL_API __declspec(dllimport)
#endif
#else
#define SGRL_API __attribute__((visibility("default")))
#endif

/* The ABI version: bumped on any change that breaks a client built against an older
 * header (a changed struct layout, call signature or constant). It is the SONAME's
 * number (libsgrl_plugin.so.1). Compare with sgrl_abi_version() at start-up. */
#define SGRL_ABI_VERSION 1

#ifdef __cplusplus
extern "C" {
#endif

/* ---- statuses and errors ------------------------------------------------------------ */

typedef enum sgrl_status {
  SGRL_OK = 0,
  SGRL_ERROR_INVALID_ARGUMENT = 1, /* a NULL pointer, NaN, unfilled def or value out of its limits */
  SGRL_ERROR_IO = 2,               /* a file could not be read */
  SGRL_ERROR_BAD_ASSET = 3,        /* the .nav bytes are damaged, truncated or of another version */
  SGRL_ERROR_STALE_HANDLE = 4,     /* a null handle, or one of a removed object or of another world */
  SGRL_ERROR_INTERNAL = 5,         /* a bug in sgrl (please report it with the message) */
  SGRL_ERROR_OUT_OF_MEMORY = 6,    /* an allocation failed */
  SGRL_ERROR_BUFFER_TOO_SMALL = 7  /* a caller buffer is shorter than *count, which holds the need */
} sgrl_status;

/** Library version, "major.minor.patch" (static string). */
SGRL_API const char* sgrl_version(void);
/** The ABI version the library was built with; equal to SGRL_ABI_VERSION of its header. */
SGRL_API int sgrl_abi_version(void);
/** A fixed English description of a status code (static string; "unknown status" for others). */
SGRL_API const char* sgrl_status_string(sgrl_status status);
/** The message of this thread's last status-returning call: "" if it succeeded. Never NULL. */
SGRL_API const char* sgrl_last_error(void);

/* ---- plain values -------------------------------------------------------------------- */

/** A world point, world units. */
typedef struct sgrl_point {
  double x;
  double y;
} sgrl_point;

/** Handles: values, copied freely. All-zero bits is null; a handle of a removed object,
 * or of another world, is stale: every call detects it (SGRL_ERROR_STALE_HANDLE). The
 * bits are opaque (slot, generation and world tag); compare handles with ==. */
typedef struct sgrl_agent_id {
  uint64_t bits;
} sgrl_agent_id;
typedef struct sgrl_obstacle_id {
  uint64_t bits;
} sgrl_obstacle_id;

/** A world: one baked level (.nav), its agents and run-time obstacles. Opaque. */
typedef struct sgrl_world sgrl_world;

/* What sgrl_*_def_default writes into the stamp field; a def without it is refused. */
#define SGRL_DEF_STAMP 0x5347524Cu /* "SGRL" */

/* ---- world --------------------------------------------------------------------------- */

/** World settings. Fill with sgrl_world_def_default, then change fields. */
typedef struct sgrl_world_def {
  double fixed_step_seconds; /* length of one fixed step, s; > 0, at most every agent's decision interval (0.1) */
  int32_t max_fixed_steps;   /* most fixed steps one sgrl_world_step runs; >= 1 (5); the rest is dropped */
  int32_t snap_radius;       /* cells a blocked start or goal cell moves to a free one; 0 to 64 (3) */
  int32_t decision_workers;  /* threads of the decision phase, the caller's included; 1 to 64 (1) */
  int32_t stagger_decisions; /* non-zero: spread decisions over the fixed steps (crowds); default 0 */
  uint32_t stamp;            /* SGRL_DEF_STAMP, set by sgrl_world_def_default */
} sgrl_world_def;

/** Fills every field of def with its default. SGRL_ERROR_INVALID_ARGUMENT if def is NULL. */
SGRL_API sgrl_status sgrl_world_def_default(sgrl_world_def* def);

/** Loads the .nav file at nav_path and makes a world on it with default settings. *out
 * receives the world (destroy it with sgrl_world_destroy); it is NULL on failure.
 * Errors: INVALID_ARGUMENT (NULL), IO (unreadable file), BAD_ASSET. */
SGRL_API sgrl_status sgrl_world_create(const char* nav_path, sgrl_world** out);
/** The same from the bytes of a .nav (copied: the caller may free them on return). */
SGRL_API sgrl_status sgrl_world_create_from_memory(const void* bytes, size_t size, sgrl_world** out);
/** sgrl_world_create with settings (def filled by sgrl_world_def_default; NULL for the defaults). */
SGRL_API sgrl_status sgrl_world_create_with_def(const char* nav_path, const sgrl_world_def* def, sgrl_world** out);
/** sgrl_world_create_from_memory with settings (def as for sgrl_world_create_with_def). */
SGRL_API sgrl_status sgrl_world_create_from_memory_with_def(const void* bytes, size_t size, const sgrl_world_def* def,
                                                            sgrl_world** out);
/** Destroys the world with its agents and obstacles; every handle of it becomes useless.
 * NULL is accepted (SGRL_OK). The world pointer must not be used afterwards. */
SGRL_API sgrl_status sgrl_world_destroy(sgrl_world* world);

/** What the last sgrl_world_step did. */
typedef struct sgrl_step_info {
  int32_t fixed_steps;    /* fixed steps it ran */
  int32_t reserved;       /* 0 */
  double dropped_seconds; /* frame time dropped beyond max_fixed_steps, s */
  double alpha;           /* fraction of a fixed step left over, [0, 1): draw at previous + alpha * (now - previous) */
  double simulated_seconds; /* fixed steps run so far x fixed_step_seconds */
} sgrl_step_info;

/** Advances the world by dt seconds (finite, >= 0; any frame time: the same total time
 * gives the same bits). Replaces the events read by sgrl_world_get_events. */
SGRL_API sgrl_status sgrl_world_step(sgrl_world* world, double dt);
/** What the last sgrl_world_step did (all zero before the first). */
SGRL_API sgrl_status sgrl_world_get_step_info(const sgrl_world* world, sgrl_step_info* out);
/** Number of live agents and obstacles. Either out pointer may be NULL. */
SGRL_API sgrl_status sgrl_world_get_counts(const sgrl_world* world, size_t* agents, size_t* obstacles);

/* ---- buffers: the count protocol -------------------------------------------------------
 * Calls that hand back a sequence take (buffer, capacity, count): *count always receives
 * the number of items there are. buffer NULL with capacity 0 asks for the count only
 * (SGRL_OK). A buffer shorter than that gives SGRL_ERROR_BUFFER_TOO_SMALL and writes no
 * item; call again with at least *count items. buffer NULL with capacity > 0 is
 * INVALID_ARGUMENT. */

/* ---- agents ------------------------------------------------------------------------------ */

typedef enum sgrl_agent_status {
  SGRL_AGENT_IDLE = 0,        /* no goal */
  SGRL_AGENT_MOVING = 1,      /* following its plan */
  SGRL_AGENT_ARRIVED = 2,     /* within the final tolerance of its goal */
  SGRL_AGENT_UNREACHABLE = 3, /* set_goal found no path; it stays */
  SGRL_AGENT_STUCK = 4        /* no progress for stuck_seconds (after one re-plan, if allowed); stopped */
} sgrl_agent_status;

typedef enum sgrl_action {
  SGRL_ACTION_NONE = -1, /* no action held (before the first decision, or turning on the spot) */
  SGRL_ACTION_FORWARD = 0,
  SGRL_ACTION_LEFT = 1,
  SGRL_ACTION_RIGHT = 2
} sgrl_action;

typedef enum sgrl_policy_kind {
  SGRL_POLICY_SUBGOAL_APPROACHING = 0, /* SA */
  SGRL_POLICY_OBSTACLE_AVOIDING = 1    /* OA */
} sgrl_policy_kind;

typedef enum sgrl_hand_over {
  SGRL_HAND_OVER_NEAREST_READING = 0, /* paper Fig. 5: OA acts while the nearest reading is below D_sa */
  SGRL_HAND_OVER_BLOCKED_WAY = 1      /* ... and the straight way to the subgoal is not clear */
} sgrl_hand_over;

/** An agent's settings. Fill with sgrl_agent_def_default (the paper's agent) or
 * sgrl_agent_def_tight_spaces, then set x, y, theta (and any other field); a def neither
 * filled is refused. */
typedef struct sgrl_agent_def {
  double x;                       /* start, world units; inside the map, the disk on free ground */
  double y;                       /* start, world units */
  double theta;                   /* start heading, radians CCW from +x; finite (0) */
  double radius;                  /* collision disk radius, world units; > 0, at most the asset's alert radius (0.3) */
  double wheel_radius;            /* R, world units; > 0 (1.0) */
  double track_width;             /* distance between the tracks, world units; > 0 (1.0) */
  double decision_interval;       /* s one action is held; a whole number of fixed steps (0.5) */
  double safe_distance;           /* D_sa: OA acts when the nearest reading is below it, world units; >= 0 (1.5) */
  double release_margin;          /* OA keeps acting until the reading is >= D_sa + this, world units; >= 0 (0) */
  double subgoal_tolerance;       /* pass an intermediate subgoal within this, world units; >= 0 (1.5) */
  double final_goal_tolerance;    /* arrive within this of the goal, world units; >= 0 (0.5) */
  double stuck_seconds;           /* s without progress that count as stuck; finite, > 0 (10) */
  double stuck_radius;            /* world units an agent must leave to count as progress; finite, > 0 (1.25) */
  double lane_offset;             /* world units intermediate subgoals move right of travel (left if < 0); 0 */
  double look_ahead_margin;       /* clearance look_ahead keeps, world units; finite, >= 0 (0.05) */
  uint64_t user_data;             /* handed back in the agent's events and state (0) */
  int32_t use_obstacle_avoidance; /* 0: the SA policy alone drives it (the paper's baseline); default 1 */
  int32_t replan_when_stuck;      /* non-zero: plan again once when stuck before stopping; default 1 */
  int32_t straighten_plan;        /* non-zero: drop subgoals a straight free leg can skip; default 0 */
  int32_t look_ahead;             /* non-zero: check each action's whole move before taking it; default 0 */
  int32_t hand_over;              /* SGRL_HAND_OVER_*: when OA may act (NEAREST_READING) */
  int32_t hold_course;            /* non-zero: the course rule adjusts SA's turns (AgentDef::holdCourse); default 0 */
  uint32_t stamp;                 /* SGRL_DEF_STAMP, set by the sgrl_agent_def_* fills: do not set it by hand */
} sgrl_agent_def;

/** An agent, read by value. */
typedef struct sgrl_agent_state {
  double x; /* now, world units */
  double y;
  double theta;      /* radians, [-pi, pi] */
  double previous_x; /* before the last fixed step (interpolate with sgrl_step_info.alpha) */
  double previous_y;
  double previous_theta;
  double linear_velocity;      /* of the action held, world units / s (0 when not moving) */
  double angular_velocity;     /* rad / s, positive counter-clockwise */
  double remaining_distance;   /* straight to the current subgoal, then along the plan, world units */
  int32_t status;              /* SGRL_AGENT_* */
  int32_t action;              /* SGRL_ACTION_* */
  int32_t policy;              /* SGRL_POLICY_*: which policy chose the action */
  int32_t turning_in_place;    /* non-zero: turning on the spot after a stuck re-plan */
  uint64_t subgoal_index;      /* the subgoal approached; == subgoal_count once arrived */
  uint64_t subgoal_count;      /* subgoals of the plan (sgrl_agent_get_path), the goal included */
  uint64_t decisions;          /* decisions taken since the goal was set */
  uint64_t action_changes;     /* decisions whose action differed from the one before */
  uint64_t avoiding_decisions; /* decisions the OA policy took */
  uint64_t blocked_moves;      /* fixed steps refused because the move would overlap something */
  uint64_t replans;            /* plans made again because the agent was stuck */
  uint64_t user_data;          /* the def's */
} sgrl_agent_state;

/** Fills every field of def with its default, the paper's agent (stamp included). */
SGRL_API sgrl_status sgrl_agent_def_default(sgrl_agent_def* def);
/** Fills def for levels whose corridors and doors are a few agent widths across (a 0.3 m
 * robot in a building baked in metres, an NPC of a third of a tile): the defaults with
 * look_ahead on (margin 0), straighten_plan on, SGRL_HAND_OVER_BLOCKED_WAY and
 * subgoal_tolerance 0.5 (docs/real-scale.md). */
SGRL_API sgrl_status sgrl_agent_def_tight_spaces(sgrl_agent_def* def);
/** Adds an idle agent; *out receives its handle (null on failure). Errors: NULL, an
 * unfilled def, NaN, a field outside its limits (named), a centre outside the map or a
 * disk overlapping the map, an obstacle or another agent (named). */
SGRL_API sgrl_status sgrl_agent_add(sgrl_world* world, const sgrl_agent_def* def, sgrl_agent_id* out);
/** Removes the agent; its handle (and copies) become stale. */
SGRL_API sgrl_status sgrl_agent_remove(sgrl_world* world, sgrl_agent_id agent);
/** Plans from the agent's pose to (x, y) at once and starts moving. No path is not an
 * error: the agent's status becomes SGRL_AGENT_UNREACHABLE and a PATH_NOT_FOUND event
 * follows with the next step. Errors: stale handle, NaN goal. */
SGRL_API sgrl_status sgrl_agent_set_goal(sgrl_world* world, sgrl_agent_id agent, double x, double y);
/** Stops the agent where it is; status SGRL_AGENT_IDLE. */
SGRL_API sgrl_status sgrl_agent_clear_goal(sgrl_world* world, sgrl_agent_id agent);
/** Moves the agent to the pose at once, keeping its handle and goal (planning again from
 * there). Errors: stale handle, NaN, a disk there overlapping something (named). */
SGRL_API sgrl_status sgrl_agent_teleport(sgrl_world* world, sgrl_agent_id agent, double x, double y, double theta);
/** The agent now, into *out. */
SGRL_API sgrl_status sgrl_agent_get_state(const sgrl_world* world, sgrl_agent_id agent, sgrl_agent_state* out);
/** The agent's plan, its subgoals as world points (the last is the goal), count protocol. */
SGRL_API sgrl_status sgrl_agent_get_path(const sgrl_world* world, sgrl_agent_id agent, sgrl_point* points,
                                         size_t capacity, size_t* count);

/* ---- obstacles ---------------------------------------------------------------------------
 * Run-time obstacles every agent's sensors see from its next decision on. Plans already
 * made are kept (agents avoid them with the OA policy); they do not enter path queries.
 * Errors of add and move: NULL, NaN, zero or negative size, a bad polygon, or an agent
 * overlapped by the new place (nothing changes then). */

/** How an obstacle enters planning; set per world for the obstacles added after it. */
typedef enum sgrl_obstacle_planning {
  SGRL_OBSTACLE_SENSED_ONLY = 0, /* the sensors see it, plans do not (paper Figure 7); the default */
  SGRL_OBSTACLE_REPAIR = 1       /* also written into planning: plans made afterwards go around it */
} sgrl_obstacle_planning;

/** Obstacles added from now on enter planning this way (SGRL_OBSTACLE_*); those already
 * added keep theirs. SGRL_ERROR_INVALID_ARGUMENT for NULL or another value. */
SGRL_API sgrl_status sgrl_world_set_obstacle_planning(sgrl_world* world, int32_t planning);

/** A box centred on (cx, cy), half sizes half_w, half_h (world units, > 0), rotated by angle. */
SGRL_API sgrl_status sgrl_obstacle_add_box(sgrl_world* world, double cx, double cy, double half_w, double half_h,
                                           double angle, sgrl_obstacle_id* out);
/** A circle of radius (world units, > 0) centred on (cx, cy). */
SGRL_API sgrl_status sgrl_obstacle_add_circle(sgrl_world* world, double cx, double cy, double radius,
                                              sgrl_obstacle_id* out);
/** A convex polygon: vertices (3 to 8, either winding, strictly convex, at least 0.005
 * apart) in its own frame, placed at (cx, cy) and rotated by angle. */
SGRL_API sgrl_status sgrl_obstacle_add_polygon(sgrl_world* world, const sgrl_point* vertices, size_t vertex_count,
                                               double cx, double cy, double angle, sgrl_obstacle_id* out);
/** Teleports the obstacle's frame to (cx, cy) and angle; it stays where it was on error. */
SGRL_API sgrl_status sgrl_obstacle_move(sgrl_world* world, sgrl_obstacle_id obstacle, double cx, double cy,
                                        double angle);
/** Removes the obstacle; its handle becomes stale. */
SGRL_API sgrl_status sgrl_obstacle_remove(sgrl_world* world, sgrl_obstacle_id obstacle);

/* ---- events -------------------------------------------------------------------------------- */

typedef enum sgrl_event_kind {
  SGRL_EVENT_SUBGOAL_REACHED = 0, /* an intermediate subgoal was passed (subgoal_index) */
  SGRL_EVENT_GOAL_REACHED = 1,    /* the goal was reached; once per set_goal */
  SGRL_EVENT_PATH_NOT_FOUND = 2,  /* set_goal found no path */
  SGRL_EVENT_BLOCKED_MOVE = 3,    /* a fixed step's move would have overlapped something (blocked_by) */
  SGRL_EVENT_REPLANNED = 4,       /* the agent was stuck and planned again */
  SGRL_EVENT_STUCK = 5            /* the agent was stuck (again) and stopped */
} sgrl_event_kind;

typedef enum sgrl_body_kind {
  SGRL_BODY_MAP = 0,      /* the level's blocked cells */
  SGRL_BODY_BOUNDARY = 1, /* outside the map */
  SGRL_BODY_OBSTACLE = 2, /* a run-time obstacle */
  SGRL_BODY_AGENT = 3     /* another agent */
} sgrl_body_kind;

typedef struct sgrl_event {
  int32_t kind;           /* SGRL_EVENT_* */
  int32_t blocked_by;     /* SGRL_BODY_*, for BLOCKED_MOVE (else SGRL_BODY_MAP) */
  sgrl_agent_id agent;    /* whose event (may be stale by the time it is read) */
  uint64_t user_data;     /* the agent's def.user_data */
  uint64_t subgoal_index; /* SUBGOAL_REACHED: the subgoal passed */
} sgrl_event;

/** The events of the last sgrl_world_step, in order (count protocol). They stay until the
 * next step, whatever else is called. */
SGRL_API sgrl_status sgrl_world_get_events(const sgrl_world* world, sgrl_event* events, size_t capacity, size_t* count);
/** The agents whose pose changed in the last sgrl_world_step, in slot order (count protocol). */
SGRL_API sgrl_status sgrl_world_get_moved_agents(const sgrl_world* world, sgrl_agent_id* agents, size_t capacity,
                                                 size_t* count);

/* ---- the map ------------------------------------------------------------------------- */

/** The level's grid: enough to draw it. */
typedef struct sgrl_map_info {
  int32_t width;    /* cells */
  int32_t height;   /* cells */
  double cell_size; /* world units per cell */
  double origin_x;  /* world position of the lower-left corner of cell (0, 0) */
  double origin_y;
} sgrl_map_info;

/** Which cells sgrl_world_get_map_cells reports as blocked. */
typedef enum sgrl_map_layer {
  SGRL_MAP_BLOCKED = 0, /* the level's walls */
  SGRL_MAP_PLANNING = 1 /* the walls, the alert cells and the cells of obstacles written into planning */
} sgrl_map_layer;

/** The grid's size, cell size and origin. */
SGRL_API sgrl_status sgrl_world_get_map_info(const sgrl_world* world, sgrl_map_info* out);
/** One byte per cell (1 blocked, 0 free), row y = 0 (the bottom row) first, x left to right
 * within a row: width x height bytes. Count protocol: *count is set to width x height;
 * with capacity too small nothing is written and SGRL_ERROR_BUFFER_TOO_SMALL is returned
 * (cells may be NULL with capacity 0 to ask for the count). */
SGRL_API sgrl_status sgrl_world_get_map_cells(const sgrl_world* world, int32_t layer, uint8_t* cells, size_t capacity,
                                              size_t* count);

/* ---- path queries -------------------------------------------------------------------------- */

typedef enum sgrl_path_result {
  SGRL_PATH_FOUND = 0,
  SGRL_PATH_START_BLOCKED = 1, /* start cell blocked, no free cell within the snap radius */
  SGRL_PATH_GOAL_BLOCKED = 2,  /* goal cell blocked, no free cell within the snap radius */
  SGRL_PATH_UNREACHABLE = 3    /* start and goal free but not connected */
} sgrl_path_result;

typedef struct sgrl_path_info {
  int32_t result;        /* SGRL_PATH_* */
  int32_t start_snapped; /* non-zero: the start cell was blocked and moved to a free one */
  int32_t goal_snapped;  /* non-zero: the goal cell was blocked and moved */
  int32_t reserved;      /* 0 */
  double length;         /* FOUND: octile length of the cell path, world units (shortest on the planning grid) */
} sgrl_path_info;

/** A path query on the level's subgoal graph (its planning grid: the map with the alert
 * areas blocked; run-time obstacles not included), from one world point to another.
 * points receive the waypoints, start cell to goal cell, as cell centres (count
 * protocol; 0 when not found). No path is not an error: info->result says why. info
 * may be NULL. */
SGRL_API sgrl_status sgrl_world_find_path(const sgrl_world* world, double start_x, double start_y, double goal_x,
                                          double goal_y, sgrl_point* points, size_t capacity, size_t* count,
                                          sgrl_path_info* info);

#ifdef __cplusplus
}
#endif
#endif
