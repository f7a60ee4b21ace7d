"""Tests of the Python package sgrl over the C plugin (run by ctest: plugin.python).

Environment: SGRL_PLUGIN_LIBRARY (the .so) and SGRL_TEST_NAV (a baked office level,
samples/office). Checks are against geometry computed here and against a second world
driven the same way, never against numbers copied from a run."""

import ctypes
import math
import os
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import sgrl  # noqa: E402
from sgrl import _native  # noqa: E402

NAV = os.environ.get("SGRL_TEST_NAV", "")
ROUTES = [((3.5, 3.5), (46.5, 46.5)), ((44.5, 5.5), (5.5, 44.5)), ((16.5, 18.5), (44.5, 25.5))]


def octile(a, b):
    dx, dy = abs(a[0] - b[0]), abs(a[1] - b[1])
    return max(dx, dy) - min(dx, dy) + math.sqrt(2.0) * min(dx, dy)


class WorldTest(unittest.TestCase):
    def setUp(self):
        self.assertTrue(os.path.exists(NAV), f"SGRL_TEST_NAV={NAV!r} names no baked level (ctest sets it)")
        self.world = sgrl.World(NAV)

    def tearDown(self):
        self.world.close()

    def test_npcs_reach_their_goals_and_each_goal_event_comes_once(self):
        npcs = []
        for i, (start, goal) in enumerate(ROUTES):
            npc = self.world.add_agent(*start, theta=0.3 * i, user_data=50 + i)
            self.assertEqual(npc.set_goal(*goal), sgrl.AgentStatus.MOVING)
            npcs.append(npc)
        self.assertEqual(self.world.agent_count, len(ROUTES))
        goal_events = {npc: 0 for npc in npcs}
        for _ in range(60 * 300):
            self.world.step(1 / 60)
            for event in self.world.events():
                self.assertIn(event.agent, goal_events)
                self.assertEqual(event.user_data, 50 + npcs.index(event.agent))
                if event.kind == sgrl.EventKind.GOAL_REACHED:
                    goal_events[event.agent] += 1
            if all(npc.state().status != sgrl.AgentStatus.MOVING for npc in npcs):
                break
        for npc, (_, goal) in zip(npcs, ROUTES):
            state = npc.state()
            self.assertEqual(state.status, sgrl.AgentStatus.ARRIVED)
            self.assertLess(math.hypot(state.x - goal[0], state.y - goal[1]), 0.5)  # the final tolerance
            self.assertEqual(goal_events[npc], 1)
            self.assertEqual(state.subgoal_index, state.subgoal_count)

    def test_a_tight_spaces_agent_straightens_its_plan_and_arrives(self):
        start, goal = ROUTES[0]
        paper = self.world.add_agent(*start)
        paper.set_goal(*goal)
        paper_plan = paper.path()
        paper.remove()
        tight = self.world.add_agent(*start, preset="tight")
        tight.set_goal(*goal)
        # Straightening only drops subgoals: the tight plan is a subsequence of the paper's.
        plan = tight.path()
        self.assertLessEqual(len(plan), len(paper_plan))
        remaining = iter(paper_plan)
        self.assertTrue(all(point in remaining for point in plan))
        for _ in range(60 * 300):
            self.world.step(1 / 60)
            if tight.state().status != sgrl.AgentStatus.MOVING:
                break
        self.assertEqual(tight.state().status, sgrl.AgentStatus.ARRIVED)
        with self.assertRaises(ValueError):
            self.world.add_agent(5.5, 5.5, preset="roomy")

    def test_the_plan_ends_at_the_goal_and_its_remaining_distance_is_its_length(self):
        start, goal = ROUTES[0]
        npc = self.world.add_agent(*start)
        npc.set_goal(*goal)
        path = npc.path()
        self.assertEqual(path[-1], goal)
        length, here = 0.0, start
        for point in path:
            length += math.dist(here, point)
            here = point
        self.assertAlmostEqual(npc.state().remaining_distance, length, places=9)
        self.assertGreaterEqual(length, math.dist(start, goal))

    def test_find_path_length_is_the_octile_length_of_its_waypoints(self):
        path = self.world.find_path((3.5, 3.5), (46.5, 46.5))
        self.assertTrue(path.found)
        self.assertEqual(path.points[0], (3.5, 3.5))
        self.assertEqual(path.points[-1], (46.5, 46.5))
        total = sum(octile(a, b) for a, b in zip(path.points, path.points[1:]))
        self.assertAlmostEqual(path.length, total, places=9)
        blocked = self.world.find_path((3.5, 3.5), (500.5, 3.5))
        self.assertEqual(blocked.result, sgrl.PathResult.GOAL_BLOCKED)
        self.assertEqual(blocked.points, [])

    def test_a_world_from_bytes_moves_as_the_one_from_the_file_whatever_the_frames(self):
        with sgrl.World.from_bytes(Path(NAV).read_bytes(), stagger_decisions=False) as twin:
            a = self.world.add_agent(44.5, 5.5)
            b = twin.add_agent(44.5, 5.5)
            a.set_goal(15.5, 35.5)
            b.set_goal(15.5, 35.5)
            for _ in range(300):
                self.world.step(0.1)
                twin.step(0.025)
                twin.step(0.075)
                self.assertEqual(a.state(), b.state())  # dataclass equality: every field, exact floats

    def test_obstacles_are_added_moved_removed_and_never_overlapped(self):
        rock = self.world.add_circle(10.5, 3.5, 0.6)
        crate = self.world.add_box(30.5, 30.5, 0.5, 0.25, angle=0.3)
        wedge = self.world.add_polygon([(-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)], 40.5, 40.5)
        self.assertEqual(self.world.obstacle_count, 3)
        crate.move(31.5, 30.5, -0.2)
        crate.remove()
        wedge.remove()
        with self.assertRaises(sgrl.StaleHandleError):
            crate.move(1.0, 1.0)
        npc = self.world.add_agent(3.5, 3.5)
        npc.set_goal(18.5, 3.5)
        closest = math.inf
        for _ in range(1200):
            self.world.step(0.1)
            state = npc.state()
            closest = min(closest, math.hypot(state.x - 10.5, state.y - 3.5) - 0.6 - 0.3)
            if state.status != sgrl.AgentStatus.MOVING:
                break
        self.assertGreater(closest, -1e-3)
        self.assertIn(npc.state().status, (sgrl.AgentStatus.ARRIVED, sgrl.AgentStatus.STUCK))
        rock.remove()
        self.assertEqual(self.world.obstacle_count, 0)

    def test_misuse_raises_the_matching_exception_with_the_library_message(self):
        npc = self.world.add_agent(3.5, 3.5)
        cases = [
            (sgrl.InvalidArgumentError, lambda: npc.set_goal(math.nan, 3.5), "sgrl_agent_set_goal"),
            (sgrl.InvalidArgumentError, lambda: npc.teleport(0.5, 3.5), "sgrl_agent_teleport"),
            (sgrl.InvalidArgumentError, lambda: self.world.add_agent(3.5, 3.5), "sgrl_agent_add"),  # on npc
            (sgrl.InvalidArgumentError, lambda: self.world.add_agent(5.5, 5.5, radius=0.0), "sgrl_agent_add"),
            (sgrl.InvalidArgumentError, lambda: self.world.add_box(20.5, 20.5, 0.0, 0.5), "sgrl_obstacle_add_box"),
            (sgrl.InvalidArgumentError, lambda: self.world.add_circle(20.5, math.inf, 0.5),
             "sgrl_obstacle_add_circle"),
            (sgrl.InvalidArgumentError, lambda: self.world.add_polygon([(0, 0), (1, 0)], 20.5, 20.5),
             "sgrl_obstacle_add_polygon"),
            (sgrl.InvalidArgumentError, lambda: self.world.step(-1.0), "sgrl_world_step"),
            (sgrl.InvalidArgumentError, lambda: self.world.find_path((math.nan, 0), (1, 1)), "sgrl_world_find_path"),
            (sgrl.IoError, lambda: sgrl.World("/nonexistent/level.nav"), "sgrl_world_create"),
            (sgrl.BadAssetError, lambda: sgrl.World.from_bytes(b"not a level"), "sgrl_world_create_from_memory"),
            (sgrl.InvalidArgumentError, lambda: sgrl.World(NAV, fixed_step_seconds=0.0), "fixedStepSeconds"),
        ]
        for error_type, call, named in cases:
            with self.subTest(named=named), self.assertRaises(error_type) as raised:
                call()
            self.assertIn(named, str(raised.exception))
            self.assertIsInstance(raised.exception, sgrl.SgrlError)
        with self.assertRaises(TypeError):
            self.world.add_agent(5.5, 5.5, radious=0.2)
        npc.remove()
        for call in (npc.state, npc.path, npc.remove, npc.clear_goal, lambda: npc.set_goal(5.5, 5.5)):
            with self.assertRaises(sgrl.StaleHandleError) as raised:
                call()
            self.assertEqual(raised.exception.status, sgrl.Status.STALE_HANDLE)
            self.assertTrue(raised.exception.message)

    def test_an_unfilled_def_is_refused_by_the_library(self):
        raw = _native.AgentDef(x=3.5, y=3.5, radius=0.3)  # never through sgrl_agent_def_default
        handle = _native.AgentId()
        status = _native.lib.sgrl_agent_add(self.world._live(), ctypes.byref(raw), ctypes.byref(handle))
        self.assertEqual(status, sgrl.Status.INVALID_ARGUMENT)
        self.assertIn(b"sgrl_agent_def_default", _native.lib.sgrl_last_error())
        self.assertEqual(handle.bits, 0)

    def test_a_closed_world_refuses_calls_and_keeps_no_dangling_pointer(self):
        world = sgrl.World(NAV)
        npc = world.add_agent(3.5, 3.5)
        world.close()
        world.close()  # idempotent
        self.assertTrue(world.closed)
        with self.assertRaises(sgrl.InvalidArgumentError):
            npc.state()
        with self.assertRaises(sgrl.InvalidArgumentError):
            world.step(0.1)

    def test_defaults_match_the_documented_ones(self):
        raw = _native.AgentDef()
        self.assertEqual(_native.lib.sgrl_agent_def_default(ctypes.byref(raw)), 0)
        self.assertEqual((raw.radius, raw.decision_interval, raw.safe_distance, raw.final_goal_tolerance),
                         (0.3, 0.5, 1.5, 0.5))
        self.assertEqual((raw.use_obstacle_avoidance, raw.replan_when_stuck, raw.stamp), (1, 1, _native.DEF_STAMP))
        world_def = _native.WorldDef()
        self.assertEqual(_native.lib.sgrl_world_def_default(ctypes.byref(world_def)), 0)
        self.assertEqual((world_def.fixed_step_seconds, world_def.max_fixed_steps, world_def.decision_workers),
                         (0.1, 5, 1))


class LibraryTest(unittest.TestCase):
    def test_versions_and_status_strings(self):
        self.assertEqual(_native.lib.sgrl_abi_version(), sgrl.ABI_VERSION)
        self.assertEqual(len(sgrl.__version__.split(".")), 3)
        self.assertEqual(sgrl.status_string(sgrl.Status.STALE_HANDLE), "handle is stale or was removed")
        self.assertEqual(sgrl.status_string(999), "unknown status")


if __name__ == "__main__":
    unittest.main()
