/* The C plugin driven from C alone (built -std=c99 -pedantic, warnings as errors): NPCs
 * crossing a baked level to their goals, run-time obstacles, the events' count protocol,
 * and every misuse the ABI promises to refuse (NULL, NaN, stale and foreign handles, an
 * unfilled def, a zero-size obstacle, short buffers) with a status and a message.
 * Checks are against geometry computed here (distances to goals and obstacles, path
 * lengths), never against numbers copied from a run.
 * Usage: test_plugin_c level.nav   (ctest passes the office that `sgrl bake` made) */
#include <math.h>
#include <sgrl/sgrl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

#define CHECK(condition)                                                            \
  do {                                                                              \
    if (!(condition)) {                                                             \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #condition); \
      ++failures;                                                                   \
    }                                                                               \
  } while (0)

/* A call that must succeed, with an empty message. */
#define CHECK_OK(call)                                                                                           \
  do {                                                                                                           \
    sgrl_status check_ok_status = (call);                                                                        \
    if (check_ok_status != SGRL_OK) {                                                                            \
      fprintf(stderr, "%s:%d: %s gave %s: %s\n", __FILE__, __LINE__, #call, sgrl_status_string(check_ok_status), \
              sgrl_last_error());                                                                                \
      ++failures;                                                                                                \
    } else if (sgrl_last_error()[0] != '\0') {                                                                   \
      fprintf(stderr, "%s:%d: %s succeeded but left a message\n", __FILE__, __LINE__, #call);                    \
      ++failures;                                                                                                \
    }                                                                                                            \
  } while (0)

/* A call that must be refused with `expected` and a message that names the call. */
static void expect_refused(sgrl_status got, sgrl_status expected, const char* call_name, const char* what, int line) {
  const char* message = sgrl_last_error();
  if (got != expected) {
    fprintf(stderr, "line %d: %s: expected %s, got %s (%s)\n", line, what, sgrl_status_string(expected),
            sgrl_status_string(got), message);
    ++failures;
  } else if (message == NULL || message[0] == '\0' || strstr(message, call_name) == NULL) {
    fprintf(stderr, "line %d: %s: the message \"%s\" does not name %s\n", line, what, message ? message : "(null)",
            call_name);
    ++failures;
  }
}
#define CHECK_REFUSED(call, expected, call_name) expect_refused((call), (expected), call_name, #call, __LINE__)

static double distance(double ax, double ay, double bx, double by) {
  return sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by));
}

static unsigned char* read_file(const char* path, size_t* size) {
  FILE* file = fopen(path, "rb");
  unsigned char* bytes;
  long length;
  if (file == NULL) return NULL;
  fseek(file, 0, SEEK_END);
  length = ftell(file);
  fseek(file, 0, SEEK_SET);
  bytes = (unsigned char*)malloc((size_t)length);
  if (bytes != NULL && fread(bytes, 1, (size_t)length, file) != (size_t)length) {
    free(bytes);
    bytes = NULL;
  }
  fclose(file);
  *size = (size_t)length;
  return bytes;
}

/* ---- NPCs to their goals ------------------------------------------------------------ */

#define NPC_COUNT 4
static const double npc_routes[NPC_COUNT][4] = {
    {3.5, 3.5, 46.5, 46.5}, {44.5, 5.5, 5.5, 44.5}, {16.5, 18.5, 44.5, 25.5}, {24.5, 44.5, 32.5, 17.5}};

/* The events of the last step, read with the count protocol (size query, then fill). */
static size_t read_events(const sgrl_world* world, sgrl_event* events, size_t capacity) {
  size_t count = 0;
  CHECK_OK(sgrl_world_get_events(world, NULL, 0, &count));
  CHECK(count <= capacity);
  if (count == 0 || count > capacity) return 0;
  {
    size_t filled = 0;
    CHECK_OK(sgrl_world_get_events(world, events, capacity, &filled));
    CHECK(filled == count);
  }
  return count;
}

static void test_npcs_reach_their_goals(sgrl_world* world) {
  sgrl_agent_id npcs[NPC_COUNT];
  int goal_events[NPC_COUNT] = {0};
  uint64_t next_subgoal[NPC_COUNT] = {0};
  sgrl_event events[256];
  sgrl_agent_def def;
  sgrl_step_info info;
  int i, frame, arrived = 0;
  size_t agents = 0;

  for (i = 0; i < NPC_COUNT; ++i) {
    CHECK_OK(sgrl_agent_def_default(&def));
    def.x = npc_routes[i][0];
    def.y = npc_routes[i][1];
    def.theta = 0.5 * i;
    def.user_data = 100 + (uint64_t)i;
    CHECK_OK(sgrl_agent_add(world, &def, &npcs[i]));
    CHECK(npcs[i].bits != 0);
    CHECK_OK(sgrl_agent_set_goal(world, npcs[i], npc_routes[i][2], npc_routes[i][3]));
  }
  CHECK_OK(sgrl_world_get_counts(world, &agents, NULL));
  CHECK(agents == NPC_COUNT);

  /* The plan: subgoals from the start to the goal as given, and its remaining distance
   * is the polyline's length from the agent's pose (computed here). */
  for (i = 0; i < NPC_COUNT; ++i) {
    sgrl_point path[64];
    size_t count = 0, k;
    sgrl_agent_state state;
    double length = 0.0, px = npc_routes[i][0], py = npc_routes[i][1];
    CHECK_OK(sgrl_agent_get_path(world, npcs[i], NULL, 0, &count));
    CHECK(count >= 2 && count <= 64);
    if (count < 1 || count > 64) continue;
    CHECK_OK(sgrl_agent_get_path(world, npcs[i], path, 64, &count));
    CHECK(path[count - 1].x == npc_routes[i][2] && path[count - 1].y == npc_routes[i][3]);
    for (k = 0; k < count; ++k) {
      length += distance(px, py, path[k].x, path[k].y);
      px = path[k].x;
      py = path[k].y;
    }
    CHECK_OK(sgrl_agent_get_state(world, npcs[i], &state));
    CHECK(state.status == SGRL_AGENT_MOVING);
    CHECK(state.subgoal_count == count);
    CHECK(state.action == SGRL_ACTION_NONE); /* nothing decided before the first step */
    CHECK(fabs(state.remaining_distance - length) < 1e-9 * (1.0 + length));
    /* The straight line is the shortest there is. */
    CHECK(length >= distance(npc_routes[i][0], npc_routes[i][1], npc_routes[i][2], npc_routes[i][3]) - 1e-9);
  }

  for (frame = 0; frame < 60 * 300 && arrived < NPC_COUNT; ++frame) {
    size_t count, e;
    CHECK_OK(sgrl_world_step(world, 1.0 / 60.0));
    count = read_events(world, events, sizeof events / sizeof events[0]);
    for (e = 0; e < count; ++e) {
      for (i = 0; i < NPC_COUNT; ++i)
        if (events[e].agent.bits == npcs[i].bits) break;
      CHECK(i < NPC_COUNT);
      if (i == NPC_COUNT) continue;
      CHECK(events[e].user_data == 100 + (uint64_t)i);
      if (events[e].kind == SGRL_EVENT_SUBGOAL_REACHED) {
        CHECK(events[e].subgoal_index >= next_subgoal[i]); /* in order along the plan */
        next_subgoal[i] = events[e].subgoal_index + 1;
      } else if (events[e].kind == SGRL_EVENT_GOAL_REACHED) {
        ++goal_events[i];
      } else {
        CHECK(events[e].kind == SGRL_EVENT_BLOCKED_MOVE || events[e].kind == SGRL_EVENT_REPLANNED);
      }
    }
    arrived = 0;
    for (i = 0; i < NPC_COUNT; ++i) {
      sgrl_agent_state state;
      CHECK_OK(sgrl_agent_get_state(world, npcs[i], &state));
      if (state.status == SGRL_AGENT_ARRIVED) ++arrived;
      CHECK(state.status == SGRL_AGENT_MOVING || state.status == SGRL_AGENT_ARRIVED);
    }
  }
  CHECK(arrived == NPC_COUNT);
  CHECK_OK(sgrl_world_get_step_info(world, &info));
  CHECK(info.simulated_seconds > 0.0 && info.alpha >= 0.0 && info.alpha < 1.0);
  for (i = 0; i < NPC_COUNT; ++i) {
    sgrl_agent_state state;
    CHECK_OK(sgrl_agent_get_state(world, npcs[i], &state));
    CHECK(goal_events[i] == 1); /* exactly once per goal */
    /* Arrived means within the final tolerance (0.5) of the goal as given. */
    CHECK(distance(state.x, state.y, npc_routes[i][2], npc_routes[i][3]) < 0.5);
    CHECK(state.subgoal_index == state.subgoal_count);
    CHECK(state.user_data == 100 + (uint64_t)i);
    CHECK(state.decisions > 0);
    CHECK_OK(sgrl_agent_remove(world, npcs[i]));
  }
  CHECK_OK(sgrl_world_get_counts(world, &agents, NULL));
  CHECK(agents == 0);
  printf("npcs: %d of %d arrived after %.1f s\n", arrived, NPC_COUNT, info.simulated_seconds);
}

/* ---- obstacles ------------------------------------------------------------------------ */

static void test_obstacles(sgrl_world* world) {
  const double radius = 0.3; /* the default agent's */
  const double rock_x = 10.5, rock_y = 3.5, rock_r = 0.6;
  const sgrl_point triangle[3] = {{-0.5, -0.5}, {0.5, -0.5}, {0.0, 0.5}};
  sgrl_obstacle_id box, rock, wedge;
  sgrl_agent_id npc;
  sgrl_agent_def def;
  size_t obstacles = 0;
  int frame, blocked_by_obstacle = 0;
  double closest = 1e9;
  sgrl_agent_state state;

  CHECK_OK(sgrl_obstacle_add_box(world, 30.5, 30.5, 0.5, 0.25, 0.3, &box));
  CHECK_OK(sgrl_obstacle_add_polygon(world, triangle, 3, 40.5, 40.5, 0.0, &wedge));
  CHECK(box.bits != 0 && wedge.bits != 0 && box.bits != wedge.bits);
  CHECK_OK(sgrl_world_get_counts(world, NULL, &obstacles));
  CHECK(obstacles == 2);
  CHECK_OK(sgrl_obstacle_move(world, box, 31.5, 30.5, -0.2));
  CHECK_OK(sgrl_obstacle_remove(world, box));
  CHECK_REFUSED(sgrl_obstacle_remove(world, box), SGRL_ERROR_STALE_HANDLE, "sgrl_obstacle_remove");
  CHECK_REFUSED(sgrl_obstacle_move(world, box, 31.5, 30.5, 0.0), SGRL_ERROR_STALE_HANDLE, "sgrl_obstacle_move");
  CHECK_OK(sgrl_obstacle_remove(world, wedge));
  CHECK_OK(sgrl_world_get_counts(world, NULL, &obstacles));
  CHECK(obstacles == 0);

  /* A rock on the straight line east along y = 3.5: the agent's plan does not know it
   * (sensed only), so it must go round or stop, and never overlap it. */
  CHECK_OK(sgrl_agent_def_default(&def));
  def.x = 3.5;
  def.y = 3.5;
  CHECK_OK(sgrl_agent_add(world, &def, &npc));
  CHECK_OK(sgrl_obstacle_add_circle(world, rock_x, rock_y, rock_r, &rock));
  /* An obstacle may not be put on an agent. */
  {
    sgrl_obstacle_id on_agent;
    CHECK_REFUSED(sgrl_obstacle_add_circle(world, 3.5, 3.5, 0.5, &on_agent), SGRL_ERROR_INVALID_ARGUMENT,
                  "sgrl_obstacle_add_circle");
    CHECK(on_agent.bits == 0);
  }
  CHECK_OK(sgrl_agent_set_goal(world, npc, 18.5, 3.5));
  for (frame = 0; frame < 10 * 120; ++frame) {
    sgrl_event events[64];
    size_t count, e;
    CHECK_OK(sgrl_world_step(world, 0.1));
    count = read_events(world, events, 64);
    for (e = 0; e < count; ++e)
      if (events[e].kind == SGRL_EVENT_BLOCKED_MOVE && events[e].blocked_by == SGRL_BODY_OBSTACLE)
        ++blocked_by_obstacle;
    CHECK_OK(sgrl_agent_get_state(world, npc, &state));
    {
      const double gap = distance(state.x, state.y, rock_x, rock_y) - rock_r - radius;
      if (gap < closest) closest = gap;
    }
    if (state.status != SGRL_AGENT_MOVING) break;
  }
  CHECK(closest > -1e-3); /* Box2D's float rounding, no more */
  CHECK(state.status == SGRL_AGENT_ARRIVED || state.status == SGRL_AGENT_STUCK);
  /* Moving the rock onto the agent is refused; it stays. */
  CHECK_REFUSED(sgrl_obstacle_move(world, rock, state.x, state.y, 0.0), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_move");
  CHECK_OK(sgrl_obstacle_move(world, rock, 10.5, 5.5, 0.0));
  CHECK_OK(sgrl_obstacle_remove(world, rock));
  CHECK_OK(sgrl_agent_remove(world, npc));
  printf("obstacles: rock passed %s, closest gap %.3f, %d blocked moves on it\n",
         state.status == SGRL_AGENT_ARRIVED ? "(arrived)" : "(stuck)", closest, blocked_by_obstacle);
}

/* ---- a plain path query ------------------------------------------------------------------ */

static void test_find_path(const sgrl_world* world) {
  sgrl_point points[128];
  size_t count = 0, k;
  sgrl_path_info info;
  double polyline = 0.0;
  CHECK_OK(sgrl_world_find_path(world, 3.5, 3.5, 46.5, 46.5, NULL, 0, &count, &info));
  CHECK(info.result == SGRL_PATH_FOUND && count >= 2 && count <= 128);
  if (count < 2 || count > 128) return;
  CHECK_OK(sgrl_world_find_path(world, 3.5, 3.5, 46.5, 46.5, points, 128, &count, &info));
  /* Cell centres of the start and goal cells (1-unit cells here). */
  CHECK(points[0].x == 3.5 && points[0].y == 3.5);
  CHECK(points[count - 1].x == 46.5 && points[count - 1].y == 46.5);
  for (k = 1; k < count; ++k) {
    const double dx = fabs(points[k].x - points[k - 1].x), dy = fabs(points[k].y - points[k - 1].y);
    const double octile = (dx > dy ? dx - dy : dy - dx) + sqrt(2.0) * (dx < dy ? dx : dy);
    polyline += octile;
  }
  /* The length is the octile length of the waypoints (cells of 1 unit), and no path is
   * shorter than the straight line. */
  CHECK(fabs(info.length - polyline) < 1e-9 * polyline);
  CHECK(info.length >= distance(3.5, 3.5, 46.5, 46.5));
  CHECK(!info.start_snapped && !info.goal_snapped);
  printf("find_path: %u waypoints, %.3f units\n", (unsigned)count, info.length);
  /* A goal far beyond the map's edge is blocked with no free cell near. */
  CHECK_OK(sgrl_world_find_path(world, 3.5, 3.5, 500.5, 3.5, points, 128, &count, &info));
  CHECK(info.result == SGRL_PATH_GOAL_BLOCKED && count == 0 && info.length == 0.0);
}

/* ---- misuse -------------------------------------------------------------------------------- */

static void test_misuse(sgrl_world* world, sgrl_world* other_world) {
  sgrl_world* made = (sgrl_world*)1;
  sgrl_agent_def def, unfilled;
  sgrl_world_def world_def;
  sgrl_agent_id npc, removed, foreign, null_agent = {0};
  sgrl_obstacle_id obstacle = {0}, null_obstacle = {0};
  sgrl_agent_state state;
  sgrl_point points[1];
  sgrl_event events[1];
  size_t count = 0;
  const double nan = strtod("nan", NULL);
  const unsigned char garbage[64] = {1, 2, 3};
  const sgrl_point line[2] = {{0, 0}, {1, 0}};
  const sgrl_point flat[3] = {{0, 0}, {1, 0}, {2, 0}};

  /* Worlds. */
  CHECK_REFUSED(sgrl_world_create(NULL, &made), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_create");
  CHECK(made == NULL);
  CHECK_REFUSED(sgrl_world_create("/nonexistent/level.nav", NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_create");
  CHECK_REFUSED(sgrl_world_create("/nonexistent/level.nav", &made), SGRL_ERROR_IO, "sgrl_world_create");
  CHECK(made == NULL);
  CHECK_REFUSED(sgrl_world_create_from_memory(garbage, sizeof garbage, &made), SGRL_ERROR_BAD_ASSET,
                "sgrl_world_create_from_memory");
  CHECK_REFUSED(sgrl_world_create_from_memory(NULL, 10, &made), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_world_create_from_memory");
  memset(&world_def, 0, sizeof world_def);
  CHECK_REFUSED(sgrl_world_create_from_memory_with_def(garbage, sizeof garbage, &world_def, &made),
                SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_create_from_memory_with_def");
  CHECK_OK(sgrl_world_def_default(&world_def));
  world_def.fixed_step_seconds = 0.0;
  CHECK_REFUSED(sgrl_world_create_with_def("/nonexistent/level.nav", &world_def, &made), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_world_create_with_def");
  CHECK_REFUSED(sgrl_world_def_default(NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_def_default");
  CHECK_OK(sgrl_world_destroy(NULL));
  CHECK_REFUSED(sgrl_world_step(NULL, 0.1), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_step");
  CHECK_REFUSED(sgrl_world_step(world, nan), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_step");
  CHECK_REFUSED(sgrl_world_step(world, -0.1), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_step");
  CHECK_REFUSED(sgrl_world_step(world, HUGE_VAL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_step");
  CHECK_REFUSED(sgrl_world_get_step_info(world, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_get_step_info");
  CHECK_REFUSED(sgrl_world_get_counts(NULL, &count, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_get_counts");

  /* Defs. */
  CHECK_REFUSED(sgrl_agent_def_default(NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_def_default");
  memset(&unfilled, 0, sizeof unfilled);
  unfilled.x = 3.5;
  unfilled.y = 3.5;
  unfilled.radius = 0.3;
  CHECK_REFUSED(sgrl_agent_add(world, &unfilled, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  CHECK(strstr(sgrl_last_error(), "sgrl_agent_def_default") != NULL); /* the fix is named */
  CHECK(npc.bits == 0);
  CHECK_OK(sgrl_agent_def_default(&def));
  def.x = 3.5;
  def.y = 3.5;
  CHECK_REFUSED(sgrl_agent_add(NULL, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  CHECK_REFUSED(sgrl_agent_add(world, NULL, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  CHECK_REFUSED(sgrl_agent_add(world, &def, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.theta = nan;
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.theta = 0.0;
  def.x = nan;
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.x = 3.5;
  def.radius = 0.0;
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.radius = 0.3;
  def.hand_over = 7; /* no such rule */
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.hand_over = SGRL_HAND_OVER_NEAREST_READING;
  CHECK_REFUSED(sgrl_agent_def_tight_spaces(NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_def_tight_spaces");
  def.x = -5.0; /* outside the map */
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.x = 0.5; /* on the office's outer wall */
  CHECK_REFUSED(sgrl_agent_add(world, &def, &npc), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add");
  def.x = 3.5;
  CHECK_OK(sgrl_agent_add(world, &def, &npc));
  CHECK_REFUSED(sgrl_agent_add(world, &def, &removed), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_add"); /* on npc */

  /* Agent calls with NULL, NaN, and null, removed and foreign handles. */
  CHECK_REFUSED(sgrl_agent_set_goal(world, npc, nan, 3.5), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_set_goal");
  CHECK_REFUSED(sgrl_agent_set_goal(world, npc, 3.5, 1e300), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_set_goal");
  CHECK_REFUSED(sgrl_agent_set_goal(NULL, npc, 3.5, 3.5), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_set_goal");
  CHECK_REFUSED(sgrl_agent_teleport(world, npc, 5.5, nan, 0.0), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_teleport");
  CHECK_REFUSED(sgrl_agent_teleport(world, npc, 5.5, 3.5, nan), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_teleport");
  CHECK_REFUSED(sgrl_agent_teleport(world, npc, 0.5, 3.5, 0.0), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_teleport");
  CHECK_REFUSED(sgrl_agent_get_state(world, npc, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_get_state");
  CHECK_REFUSED(sgrl_agent_get_state(NULL, npc, &state), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_get_state");
  CHECK_REFUSED(sgrl_agent_get_state(world, null_agent, &state), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_get_state");
  CHECK_OK(sgrl_agent_add(other_world, &def, &foreign));
  CHECK(foreign.bits != 0 && foreign.bits != npc.bits); /* another world's tag */
  CHECK_REFUSED(sgrl_agent_get_state(world, foreign, &state), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_get_state");
  CHECK_REFUSED(sgrl_agent_set_goal(world, foreign, 5.5, 5.5), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_set_goal");
  CHECK_OK(sgrl_agent_remove(other_world, foreign));
  CHECK_OK(sgrl_agent_teleport(world, npc, 5.5, 3.5, 1.0));
  CHECK_OK(sgrl_agent_get_state(world, npc, &state));
  CHECK(state.x == 5.5 && state.y == 3.5 && state.theta == 1.0 && state.status == SGRL_AGENT_IDLE);

  /* An unreachable goal is no error: the status says so, the event follows. */
  CHECK_OK(sgrl_agent_set_goal(world, npc, 500.5, 3.5));
  CHECK_OK(sgrl_agent_get_state(world, npc, &state));
  CHECK(state.status == SGRL_AGENT_UNREACHABLE);
  CHECK_OK(sgrl_world_step(world, 0.1));
  CHECK_OK(sgrl_world_get_events(world, events, 1, &count));
  CHECK(count == 1 && events[0].kind == SGRL_EVENT_PATH_NOT_FOUND && events[0].agent.bits == npc.bits);
  CHECK_OK(sgrl_agent_clear_goal(world, npc));
  CHECK_OK(sgrl_agent_get_state(world, npc, &state));
  CHECK(state.status == SGRL_AGENT_IDLE);

  /* Short buffers: the need in *count, nothing written. */
  CHECK_OK(sgrl_agent_set_goal(world, npc, 46.5, 46.5));
  CHECK_OK(sgrl_agent_get_path(world, npc, NULL, 0, &count));
  CHECK(count >= 2);
  points[0].x = -1.0;
  count = 0;
  CHECK_REFUSED(sgrl_agent_get_path(world, npc, points, 1, &count), SGRL_ERROR_BUFFER_TOO_SMALL, "sgrl_agent_get_path");
  CHECK(count >= 2 && points[0].x == -1.0);
  CHECK_REFUSED(sgrl_agent_get_path(world, npc, NULL, 5, &count), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_get_path");
  CHECK_REFUSED(sgrl_agent_get_path(world, npc, points, 1, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_agent_get_path");
  CHECK_REFUSED(sgrl_world_find_path(world, 3.5, 3.5, 46.5, 46.5, points, 1, &count, NULL), SGRL_ERROR_BUFFER_TOO_SMALL,
                "sgrl_world_find_path");
  CHECK(count >= 2);
  CHECK_REFUSED(sgrl_world_find_path(world, nan, 3.5, 46.5, 46.5, NULL, 0, &count, NULL), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_world_find_path");
  CHECK_REFUSED(sgrl_world_find_path(world, 3.5, 3.5, -1e300, 46.5, NULL, 0, &count, NULL), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_world_find_path");
  {
    int step;
    size_t need = 0;
    for (step = 0; step < 100 && need == 0; ++step) { /* until a step has an event */
      CHECK_OK(sgrl_world_step(world, 0.1));
      CHECK_OK(sgrl_world_get_events(world, NULL, 0, &need));
    }
    CHECK(need >= 1);
    count = 0;
    CHECK_REFUSED(sgrl_world_get_events(world, events, need - 1, &count), SGRL_ERROR_BUFFER_TOO_SMALL,
                  "sgrl_world_get_events");
    CHECK(count == need);
  }
  CHECK_REFUSED(sgrl_world_get_events(world, NULL, 0, NULL), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_world_get_events");
  CHECK_REFUSED(sgrl_world_get_moved_agents(world, NULL, 3, &count), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_world_get_moved_agents");

  /* Obstacles: zero or negative size, NaN, bad polygons, NULL, stale handles. */
  CHECK_REFUSED(sgrl_obstacle_add_box(world, 20.5, 20.5, 0.0, 0.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_box");
  CHECK(obstacle.bits == 0);
  CHECK_REFUSED(sgrl_obstacle_add_box(world, 20.5, 20.5, 0.5, -1.0, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_box");
  CHECK_REFUSED(sgrl_obstacle_add_box(world, 20.5, nan, 0.5, 0.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_box");
  CHECK_REFUSED(sgrl_obstacle_add_box(world, 20.5, 20.5, 0.5, 0.5, nan, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_box");
  CHECK_REFUSED(sgrl_obstacle_add_box(world, 20.5, 20.5, 0.5, 0.5, 0.0, NULL), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_box");
  CHECK_REFUSED(sgrl_obstacle_add_circle(world, 20.5, 20.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_circle");
  CHECK_REFUSED(sgrl_obstacle_add_circle(world, 20.5, 20.5, nan, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_circle");
  CHECK_REFUSED(sgrl_obstacle_add_circle(NULL, 20.5, 20.5, 0.5, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_circle");
  CHECK_REFUSED(sgrl_obstacle_add_polygon(world, line, 2, 20.5, 20.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_polygon");
  CHECK_REFUSED(sgrl_obstacle_add_polygon(world, flat, 3, 20.5, 20.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_polygon");
  CHECK_REFUSED(sgrl_obstacle_add_polygon(world, NULL, 3, 20.5, 20.5, 0.0, &obstacle), SGRL_ERROR_INVALID_ARGUMENT,
                "sgrl_obstacle_add_polygon");
  CHECK_REFUSED(sgrl_obstacle_move(world, null_obstacle, 20.5, 20.5, 0.0), SGRL_ERROR_STALE_HANDLE,
                "sgrl_obstacle_move");
  CHECK_REFUSED(sgrl_obstacle_remove(world, null_obstacle), SGRL_ERROR_STALE_HANDLE, "sgrl_obstacle_remove");
  CHECK_OK(sgrl_obstacle_add_box(world, 20.5, 20.5, 0.5, 0.5, 0.0, &obstacle));
  CHECK_REFUSED(sgrl_obstacle_move(world, obstacle, nan, 20.5, 0.0), SGRL_ERROR_INVALID_ARGUMENT, "sgrl_obstacle_move");
  CHECK_REFUSED(sgrl_obstacle_remove(other_world, obstacle), SGRL_ERROR_STALE_HANDLE, "sgrl_obstacle_remove");
  CHECK_OK(sgrl_obstacle_remove(world, obstacle));
  CHECK_REFUSED(sgrl_obstacle_remove(world, obstacle), SGRL_ERROR_STALE_HANDLE, "sgrl_obstacle_remove");

  /* A removed agent's handle is stale everywhere. */
  removed = npc;
  CHECK_OK(sgrl_agent_remove(world, npc));
  CHECK_REFUSED(sgrl_agent_remove(world, removed), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_remove");
  CHECK_REFUSED(sgrl_agent_set_goal(world, removed, 5.5, 5.5), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_set_goal");
  CHECK_REFUSED(sgrl_agent_clear_goal(world, removed), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_clear_goal");
  CHECK_REFUSED(sgrl_agent_teleport(world, removed, 5.5, 5.5, 0.0), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_teleport");
  CHECK_REFUSED(sgrl_agent_get_state(world, removed, &state), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_get_state");
  CHECK_REFUSED(sgrl_agent_get_path(world, removed, NULL, 0, &count), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_get_path");
  /* Its slot reused: the old handle stays stale (another generation). */
  CHECK_OK(sgrl_agent_add(world, &def, &npc));
  CHECK(npc.bits != removed.bits);
  CHECK_REFUSED(sgrl_agent_get_state(world, removed, &state), SGRL_ERROR_STALE_HANDLE, "sgrl_agent_get_state");
  CHECK_OK(sgrl_agent_remove(world, npc));

  /* Statuses' strings, the versions. */
  CHECK(strcmp(sgrl_status_string(SGRL_ERROR_BUFFER_TOO_SMALL), "buffer too small") == 0);
  CHECK(strcmp(sgrl_status_string((sgrl_status)999), "unknown status") == 0);
  CHECK(sgrl_abi_version() == SGRL_ABI_VERSION);
  CHECK(strchr(sgrl_version(), '.') != NULL);
  printf("misuse: every case refused with a message\n");
}

/* ---- the file and the bytes give the same world ------------------------------------------------ */

static void test_memory_world_matches_file_world(const char* path, sgrl_world* from_file) {
  size_t size = 0;
  unsigned char* bytes = read_file(path, &size);
  sgrl_world* from_memory = NULL;
  sgrl_world_def def;
  sgrl_agent_id a, b;
  sgrl_agent_def agent;
  int step;
  CHECK(bytes != NULL);
  if (bytes == NULL) return;
  CHECK_OK(sgrl_world_def_default(&def));
  CHECK_OK(sgrl_world_create_from_memory_with_def(bytes, size, &def, &from_memory));
  free(bytes); /* copied by the call */
  CHECK(from_memory != NULL);
  if (from_memory == NULL) return;
  CHECK_OK(sgrl_agent_def_default(&agent));
  agent.x = 44.5;
  agent.y = 5.5;
  CHECK_OK(sgrl_agent_add(from_file, &agent, &a));
  CHECK_OK(sgrl_agent_add(from_memory, &agent, &b));
  CHECK_OK(sgrl_agent_set_goal(from_file, a, 15.5, 35.5));
  CHECK_OK(sgrl_agent_set_goal(from_memory, b, 15.5, 35.5));
  for (step = 0; step < 200; ++step) {
    sgrl_agent_state sa, sb;
    CHECK_OK(sgrl_world_step(from_file, 0.1));
    CHECK_OK(sgrl_world_step(from_memory, 0.05));
    CHECK_OK(sgrl_world_step(from_memory, 0.05)); /* other frames, the same total time */
    CHECK_OK(sgrl_agent_get_state(from_file, a, &sa));
    CHECK_OK(sgrl_agent_get_state(from_memory, b, &sb));
    CHECK(sa.x == sb.x && sa.y == sb.y && sa.theta == sb.theta && sa.status == sb.status);
  }
  CHECK_OK(sgrl_agent_remove(from_file, a));
  CHECK_OK(sgrl_world_destroy(from_memory));
}

int main(int argc, char** argv) {
  sgrl_world* world = NULL;
  sgrl_world* other = NULL;
  if (argc != 2) {
    fprintf(stderr, "usage: %s level.nav\n", argv[0]);
    return 2;
  }
  CHECK(sgrl_last_error()[0] == '\0');
  CHECK_OK(sgrl_world_create(argv[1], &world));
  CHECK_OK(sgrl_world_create(argv[1], &other));
  if (world == NULL || other == NULL) return 1;
  test_npcs_reach_their_goals(world);
  test_obstacles(world);
  test_find_path(world);
  test_misuse(world, other);
  test_memory_world_matches_file_world(argv[1], world);
  CHECK_OK(sgrl_world_destroy(world));
  CHECK_OK(sgrl_world_destroy(other));
  if (failures != 0) {
    fprintf(stderr, "%d check(s) failed\n", failures);
    return 1;
  }
  printf("plugin C test: all checks passed\n");
  return 0;
}
