"""World, Agent and Obstacle: the Python face of the C plugin (docs/python.md).

A World owns one sgrl_world (a baked level, its agents and obstacles); Agent and Obstacle
are handles into it that keep their world alive. Every failing call raises a subclass of
sgrl.SgrlError carrying the library's message. Units: world units and radians; seconds."""

import ctypes
import dataclasses
import enum
import math
import os

from . import _native
from ._native import check, lib
from .errors import InvalidArgumentError


class AgentStatus(enum.IntEnum):
    IDLE = 0
    MOVING = 1
    ARRIVED = 2
    UNREACHABLE = 3
    STUCK = 4


class Action(enum.IntEnum):
    NONE = -1
    FORWARD = 0
    LEFT = 1
    RIGHT = 2


class Policy(enum.IntEnum):
    SUBGOAL_APPROACHING = 0
    OBSTACLE_AVOIDING = 1


class EventKind(enum.IntEnum):
    SUBGOAL_REACHED = 0
    GOAL_REACHED = 1
    PATH_NOT_FOUND = 2
    BLOCKED_MOVE = 3
    REPLANNED = 4
    STUCK = 5


class BodyKind(enum.IntEnum):
    MAP = 0
    BOUNDARY = 1
    OBSTACLE = 2
    AGENT = 3


class HandOver(enum.IntEnum):
    NEAREST_READING = 0
    BLOCKED_WAY = 1


class PathResult(enum.IntEnum):
    FOUND = 0
    START_BLOCKED = 1
    GOAL_BLOCKED = 2
    UNREACHABLE = 3


@dataclasses.dataclass(frozen=True)
class AgentState:
    """An agent, read by value (sgrl_agent_state)."""
    x: float
    y: float
    theta: float
    previous_x: float
    previous_y: float
    previous_theta: float
    linear_velocity: float
    angular_velocity: float
    remaining_distance: float
    status: AgentStatus
    action: Action
    policy: Policy
    turning_in_place: bool
    subgoal_index: int
    subgoal_count: int
    decisions: int
    action_changes: int
    avoiding_decisions: int
    blocked_moves: int
    replans: int
    user_data: int


@dataclasses.dataclass(frozen=True)
class Event:
    """One thing that happened in the last step (sgrl_event)."""
    kind: EventKind
    agent: "Agent"
    user_data: int
    subgoal_index: int
    blocked_by: BodyKind


@dataclasses.dataclass(frozen=True)
class StepInfo:
    fixed_steps: int
    dropped_seconds: float
    alpha: float
    simulated_seconds: float


@dataclasses.dataclass(frozen=True)
class Path:
    """A path query's answer: waypoints (cell centres, start to goal) and the octile
    length of the cell path in world units (0 unless found)."""
    result: PathResult
    points: list
    length: float
    start_snapped: bool
    goal_snapped: bool

    @property
    def found(self):
        return self.result == PathResult.FOUND


# The settings add_agent takes by keyword: the fields of sgrl_agent_def but the pose and stamp.
AGENT_SETTINGS = tuple(name for name, _ in _native.AgentDef._fields_
                       if name not in ("x", "y", "theta", "stamp"))
WORLD_SETTINGS = tuple(name for name, _ in _native.WorldDef._fields_ if name != "stamp")


def _fill(structure, settings, allowed, what):
    for name, value in settings.items():
        if name not in allowed:
            raise TypeError(f"{what}: unknown setting {name!r}; the settings are {', '.join(allowed)}")
        setattr(structure, name, int(value) if isinstance(value, bool) else value)


class World:
    """A baked level with its agents and obstacles.

    World(path, **settings) loads a .nav file; World.from_bytes(data, **settings) its
    bytes. settings are the fields of sgrl_world_def (fixed_step_seconds, max_fixed_steps,
    snap_radius, decision_workers, stagger_decisions). Use it from one thread at a time;
    close() (or a with block) frees it at once, else it is freed with its last reference."""

    def __init__(self, path, **settings):
        self._pointer = None
        world_def = self._world_def(settings)
        pointer = _native.World_p()
        check(lib.sgrl_world_create_with_def(os.fsencode(path), ctypes.byref(world_def), ctypes.byref(pointer)))
        self._pointer = pointer

    @classmethod
    def from_bytes(cls, data, **settings):
        world = cls.__new__(cls)
        world._pointer = None
        world_def = cls._world_def(settings)
        data = bytes(data)
        pointer = _native.World_p()
        check(lib.sgrl_world_create_from_memory_with_def(data, len(data), ctypes.byref(world_def),
                                                          ctypes.byref(pointer)))
        world._pointer = pointer
        return world

    @staticmethod
    def _world_def(settings):
        world_def = _native.WorldDef()
        check(lib.sgrl_world_def_default(ctypes.byref(world_def)))
        _fill(world_def, settings, WORLD_SETTINGS, "World")
        return world_def

    # --- lifetime -------------------------------------------------------------------------
    def close(self):
        """Frees the world now; its agents and obstacles become unusable. Idempotent."""
        if self._pointer is not None:
            pointer, self._pointer = self._pointer, None
            check(lib.sgrl_world_destroy(pointer))

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        self.close()

    def __del__(self, _destroy=lib.sgrl_world_destroy):  # bound now: module globals may be gone at exit
        if getattr(self, "_pointer", None) is not None:
            _destroy(self._pointer)
            self._pointer = None

    @property
    def closed(self):
        return self._pointer is None

    def _live(self):
        if self._pointer is None:
            raise InvalidArgumentError(_native.errors.Status.INVALID_ARGUMENT,
                                       "sgrl.World: the world is closed; make a new one")
        return self._pointer

    # --- stepping ---------------------------------------------------------------------------
    def step(self, dt):
        """Advances the world by dt seconds (finite, >= 0); returns the StepInfo."""
        check(lib.sgrl_world_step(self._live(), dt))
        return self.step_info()

    def step_info(self):
        info = _native.StepInfo()
        check(lib.sgrl_world_get_step_info(self._live(), ctypes.byref(info)))
        return StepInfo(info.fixed_steps, info.dropped_seconds, info.alpha, info.simulated_seconds)

    def events(self):
        """The events of the last step, in order (a list of Event)."""
        raw = _native.sized(lib.sgrl_world_get_events, _native.Event, self._live())
        return [Event(EventKind(e.kind), Agent(self, e.agent.bits), e.user_data, e.subgoal_index,
                      BodyKind(e.blocked_by)) for e in raw]

    def moved_agents(self):
        """The agents whose pose changed in the last step, in slot order."""
        raw = _native.sized(lib.sgrl_world_get_moved_agents, _native.AgentId, self._live())
        return [Agent(self, a.bits) for a in raw]

    def _counts(self):
        agents, obstacles = ctypes.c_size_t(), ctypes.c_size_t()
        check(lib.sgrl_world_get_counts(self._live(), ctypes.byref(agents), ctypes.byref(obstacles)))
        return agents.value, obstacles.value

    @property
    def agent_count(self):
        return self._counts()[0]

    @property
    def obstacle_count(self):
        return self._counts()[1]

    # --- agents and obstacles --------------------------------------------------------------
    def add_agent(self, x, y, theta=0.0, preset="paper", **settings):
        """An idle agent at (x, y) heading theta. preset "paper" (sgrl_agent_def_default)
        or "tight" (sgrl_agent_def_tight_spaces: corridors a few agent widths across);
        settings are sgrl_agent_def fields over it (radius, safe_distance, user_data,
        look_ahead, hand_over, ...; AGENT_SETTINGS)."""
        fills = {"paper": lib.sgrl_agent_def_default, "tight": lib.sgrl_agent_def_tight_spaces}
        if preset not in fills:
            raise ValueError(f"World.add_agent: preset {preset!r} is neither 'paper' nor 'tight'")
        agent_def = _native.AgentDef()
        check(fills[preset](ctypes.byref(agent_def)))
        agent_def.x, agent_def.y, agent_def.theta = x, y, theta
        _fill(agent_def, settings, AGENT_SETTINGS, "World.add_agent")
        handle = _native.AgentId()
        check(lib.sgrl_agent_add(self._live(), ctypes.byref(agent_def), ctypes.byref(handle)))
        return Agent(self, handle.bits)

    def add_box(self, cx, cy, half_width, half_height, angle=0.0):
        return self._add_obstacle(lib.sgrl_obstacle_add_box, cx, cy, half_width, half_height, angle)

    def add_circle(self, cx, cy, radius):
        return self._add_obstacle(lib.sgrl_obstacle_add_circle, cx, cy, radius)

    def add_polygon(self, vertices, cx, cy, angle=0.0):
        """A convex polygon: vertices [(x, y), ...] (3 to 8) in its frame, placed at (cx, cy)."""
        points = (_native.Point * max(len(vertices), 1))(*[_native.Point(x, y) for x, y in vertices])
        return self._add_obstacle(lib.sgrl_obstacle_add_polygon, points, len(vertices), cx, cy, angle)

    def _add_obstacle(self, call, *arguments):
        handle = _native.ObstacleId()
        check(call(self._live(), *arguments, ctypes.byref(handle)))
        return Obstacle(self, handle.bits)

    # --- path queries -------------------------------------------------------------------------
    def find_path(self, start, goal):
        """The level's shortest path from start (x, y) to goal (x, y): a Path."""
        info = _native.PathInfo()
        arguments = (self._live(), start[0], start[1], goal[0], goal[1])
        count = ctypes.c_size_t()
        check(lib.sgrl_world_find_path(*arguments, None, 0, ctypes.byref(count), ctypes.byref(info)))
        points = (_native.Point * max(count.value, 1))()
        check(lib.sgrl_world_find_path(*arguments, points, count.value, ctypes.byref(count), ctypes.byref(info)))
        return Path(PathResult(info.result), [(p.x, p.y) for p in points[:count.value]], info.length,
                    bool(info.start_snapped), bool(info.goal_snapped))


class _Handle:
    """A handle into a world (keeps it alive); equal when the handles are."""
    __slots__ = ("world", "bits")

    def __init__(self, world, bits):
        self.world = world
        self.bits = bits

    def _c(self):
        return self._type(self.bits)

    def __eq__(self, other):
        return type(other) is type(self) and other.world is self.world and other.bits == self.bits

    def __hash__(self):
        return hash((id(self.world), self.bits))

    def __repr__(self):
        return f"{type(self).__name__}(0x{self.bits:016x})"


class Agent(_Handle):
    """An NPC of a World. Calls on a removed agent raise StaleHandleError."""
    __slots__ = ()
    _type = _native.AgentId

    def set_goal(self, x, y):
        """Plans to (x, y) now; returns the status (MOVING, ARRIVED or UNREACHABLE)."""
        check(lib.sgrl_agent_set_goal(self.world._live(), self._c(), x, y))
        return self.state().status

    def clear_goal(self):
        check(lib.sgrl_agent_clear_goal(self.world._live(), self._c()))

    def teleport(self, x, y, theta=0.0):
        check(lib.sgrl_agent_teleport(self.world._live(), self._c(), x, y, theta))

    def remove(self):
        check(lib.sgrl_agent_remove(self.world._live(), self._c()))

    def state(self):
        raw = _native.AgentState()
        check(lib.sgrl_agent_get_state(self.world._live(), self._c(), ctypes.byref(raw)))
        values = {name: getattr(raw, name) for name, _ in _native.AgentState._fields_}
        values["status"] = AgentStatus(raw.status)
        values["action"] = Action(raw.action)
        values["policy"] = Policy(raw.policy)
        values["turning_in_place"] = bool(raw.turning_in_place)
        return AgentState(**values)

    def path(self):
        """The plan's subgoals [(x, y), ...]; the last is the goal."""
        raw = _native.sized(lib.sgrl_agent_get_path, _native.Point, self.world._live(), self._c())
        return [(p.x, p.y) for p in raw]

    @property
    def position(self):
        state = self.state()
        return state.x, state.y

    def distance_to(self, x, y):
        state = self.state()
        return math.hypot(state.x - x, state.y - y)


class Obstacle(_Handle):
    """A run-time obstacle of a World (sensed by agents, not planned around)."""
    __slots__ = ()
    _type = _native.ObstacleId

    def move(self, cx, cy, angle=0.0):
        check(lib.sgrl_obstacle_move(self.world._live(), self._c(), cx, cy, angle))

    def remove(self):
        check(lib.sgrl_obstacle_remove(self.world._live(), self._c()))
