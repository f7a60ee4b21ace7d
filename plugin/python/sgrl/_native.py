"""The C ABI of libsgrl_plugin (plugin/include/sgrl/sgrl.h) through ctypes: the library,
its structs and the prototypes of its calls, and `check`, which turns a failed status into
the exception of sgrl.errors. Everything here mirrors the header one to one; the classes
of sgrl.world are the Python face."""

import ctypes
import ctypes.util
import os
from pathlib import Path

from . import errors

ABI_VERSION = 1  # SGRL_ABI_VERSION of the header this module mirrors
DEF_STAMP = 0x5347524C  # SGRL_DEF_STAMP
LIBRARY_ENV = "SGRL_PLUGIN_LIBRARY"

c_double, c_int32, c_uint32, c_uint64, c_size_t = (
    ctypes.c_double, ctypes.c_int32, ctypes.c_uint32, ctypes.c_uint64, ctypes.c_size_t)


class Point(ctypes.Structure):
    _fields_ = [("x", c_double), ("y", c_double)]


class AgentId(ctypes.Structure):
    _fields_ = [("bits", c_uint64)]


class ObstacleId(ctypes.Structure):
    _fields_ = [("bits", c_uint64)]


class WorldDef(ctypes.Structure):
    _fields_ = [("fixed_step_seconds", c_double), ("max_fixed_steps", c_int32), ("snap_radius", c_int32),
                ("decision_workers", c_int32), ("stagger_decisions", c_int32), ("stamp", c_uint32)]


class StepInfo(ctypes.Structure):
    _fields_ = [("fixed_steps", c_int32), ("reserved", c_int32), ("dropped_seconds", c_double),
                ("alpha", c_double), ("simulated_seconds", c_double)]


class AgentDef(ctypes.Structure):
    _fields_ = [(name, c_double) for name in (
        "x", "y", "theta", "radius", "wheel_radius", "track_width", "decision_interval", "safe_distance",
        "release_margin", "subgoal_tolerance", "final_goal_tolerance", "stuck_seconds", "stuck_radius",
        "lane_offset", "look_ahead_margin")] + [("user_data", c_uint64)] + [(name, c_int32) for name in (
            "use_obstacle_avoidance", "replan_when_stuck", "straighten_plan", "look_ahead", "hand_over",
            "hold_course")] + [
                ("stamp", c_uint32)]


class AgentState(ctypes.Structure):
    _fields_ = [(name, c_double) for name in (
        "x", "y", "theta", "previous_x", "previous_y", "previous_theta", "linear_velocity", "angular_velocity",
        "remaining_distance")] + [(name, c_int32) for name in (
            "status", "action", "policy", "turning_in_place")] + [(name, c_uint64) for name in (
                "subgoal_index", "subgoal_count", "decisions", "action_changes", "avoiding_decisions",
                "blocked_moves", "replans", "user_data")]


class Event(ctypes.Structure):
    _fields_ = [("kind", c_int32), ("blocked_by", c_int32), ("agent", AgentId), ("user_data", c_uint64),
                ("subgoal_index", c_uint64)]


class PathInfo(ctypes.Structure):
    _fields_ = [("result", c_int32), ("start_snapped", c_int32), ("goal_snapped", c_int32),
                ("reserved", c_int32), ("length", c_double)]


World_p = ctypes.c_void_p  # sgrl_world* (opaque)
_P = ctypes.POINTER
_status = ctypes.c_int

# name: (argument types); every one returns sgrl_status.
_CALLS = {
    "sgrl_world_def_default": [_P(WorldDef)],
    "sgrl_world_create": [ctypes.c_char_p, _P(World_p)],
    "sgrl_world_create_from_memory": [ctypes.c_void_p, c_size_t, _P(World_p)],
    "sgrl_world_create_with_def": [ctypes.c_char_p, _P(WorldDef), _P(World_p)],
    "sgrl_world_create_from_memory_with_def": [ctypes.c_void_p, c_size_t, _P(WorldDef), _P(World_p)],
    "sgrl_world_destroy": [World_p],
    "sgrl_world_step": [World_p, c_double],
    "sgrl_world_get_step_info": [World_p, _P(StepInfo)],
    "sgrl_world_get_counts": [World_p, _P(c_size_t), _P(c_size_t)],
    "sgrl_agent_def_default": [_P(AgentDef)],
    "sgrl_agent_def_tight_spaces": [_P(AgentDef)],
    "sgrl_agent_add": [World_p, _P(AgentDef), _P(AgentId)],
    "sgrl_agent_remove": [World_p, AgentId],
    "sgrl_agent_set_goal": [World_p, AgentId, c_double, c_double],
    "sgrl_agent_clear_goal": [World_p, AgentId],
    "sgrl_agent_teleport": [World_p, AgentId, c_double, c_double, c_double],
    "sgrl_agent_get_state": [World_p, AgentId, _P(AgentState)],
    "sgrl_agent_get_path": [World_p, AgentId, _P(Point), c_size_t, _P(c_size_t)],
    "sgrl_obstacle_add_box": [World_p, c_double, c_double, c_double, c_double, c_double, _P(ObstacleId)],
    "sgrl_obstacle_add_circle": [World_p, c_double, c_double, c_double, _P(ObstacleId)],
    "sgrl_obstacle_add_polygon": [World_p, _P(Point), c_size_t, c_double, c_double, c_double, _P(ObstacleId)],
    "sgrl_obstacle_move": [World_p, ObstacleId, c_double, c_double, c_double],
    "sgrl_obstacle_remove": [World_p, ObstacleId],
    "sgrl_world_get_events": [World_p, _P(Event), c_size_t, _P(c_size_t)],
    "sgrl_world_get_moved_agents": [World_p, _P(AgentId), c_size_t, _P(c_size_t)],
    "sgrl_world_find_path": [World_p, c_double, c_double, c_double, c_double, _P(Point), c_size_t,
                             _P(c_size_t), _P(PathInfo)],
}


def _candidates():
    """Where the library may be, first match wins: $SGRL_PLUGIN_LIBRARY, next to this
    package, then the system's loader path (an install's lib folder after ldconfig, or
    LD_LIBRARY_PATH)."""
    explicit = os.environ.get(LIBRARY_ENV)
    if explicit:
        return [explicit]
    here = Path(__file__).resolve().parent
    found = [str(here / f"libsgrl_plugin.so.{ABI_VERSION}")]
    found = [path for path in found if os.path.exists(path)]
    found.append(f"libsgrl_plugin.so.{ABI_VERSION}")
    system = ctypes.util.find_library("sgrl_plugin")
    if system:
        found.append(system)
    return found


def _load():
    problems = []
    for candidate in _candidates():
        try:
            library = ctypes.CDLL(candidate)
        except OSError as error:
            problems.append(f"{candidate}: {error}")
            continue
        library.sgrl_abi_version.restype = ctypes.c_int
        library.sgrl_abi_version.argtypes = []
        if library.sgrl_abi_version() != ABI_VERSION:
            raise ImportError(f"sgrl: {candidate} has ABI version {library.sgrl_abi_version()}, this package "
                              f"speaks {ABI_VERSION}; use the library and package of one sgrl build")
        return library
    raise ImportError("sgrl: libsgrl_plugin could not be loaded; set " + LIBRARY_ENV +
                      " to its path (e.g. build/lib/libsgrl_plugin.so). Tried: " + "; ".join(problems))


lib = _load()
for _name, _arguments in _CALLS.items():
    _function = getattr(lib, _name)
    _function.argtypes = _arguments
    _function.restype = _status
for _name in ("sgrl_version", "sgrl_last_error"):
    getattr(lib, _name).argtypes = []
    getattr(lib, _name).restype = ctypes.c_char_p
lib.sgrl_status_string.argtypes = [ctypes.c_int]
lib.sgrl_status_string.restype = ctypes.c_char_p


def check(status):
    """Raises the exception of a failed status, with this thread's message."""
    if status != 0:
        message = lib.sgrl_last_error().decode("utf-8", "replace")
        raise errors.error_of(status, message)


def sized(call, item_type, *arguments):
    """The items a count-protocol call hands back: asks for the count, then fills a
    buffer of that many (again if the count grew meanwhile, which cannot happen within
    one thread's use of a world, but costs nothing to allow)."""
    count = c_size_t(0)
    check(call(*arguments, None, 0, ctypes.byref(count)))
    while True:
        buffer = (item_type * max(count.value, 1))()
        status = call(*arguments, buffer, count.value, ctypes.byref(count))
        if status != errors.Status.BUFFER_TOO_SMALL:
            check(status)
            return buffer[:count.value]
