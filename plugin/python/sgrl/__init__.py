"""sgrl for Python: NPC navigation on baked levels (.nav), over the C plugin
libsgrl_plugin through ctypes (no compiled extension). See docs/python.md.

    import sgrl
    with sgrl.World("office.nav") as world:
        npc = world.add_agent(3.5, 3.5)
        npc.set_goal(46.5, 46.5)
        while npc.state().status == sgrl.AgentStatus.MOVING:
            world.step(1 / 60)

The library is found through $SGRL_PLUGIN_LIBRARY, next to this package, or the system
loader path."""

from ._native import ABI_VERSION, lib as _lib
from .errors import (BadAssetError, BufferTooSmallError, InternalError, InvalidArgumentError, IoError,
                     OutOfMemoryError, SgrlError, StaleHandleError, Status)
from .world import (AGENT_SETTINGS, WORLD_SETTINGS, Action, Agent, AgentState, AgentStatus, BodyKind, Event,
                    EventKind, HandOver, Obstacle, Path, PathResult, Policy, StepInfo, World)

__version__ = _lib.sgrl_version().decode()


def status_string(status):
    """The C library's description of a status code."""
    return _lib.sgrl_status_string(int(status)).decode()


__all__ = [
    "ABI_VERSION", "AGENT_SETTINGS", "WORLD_SETTINGS", "Action", "Agent", "AgentState", "AgentStatus",
    "BadAssetError", "BodyKind", "BufferTooSmallError", "Event", "EventKind", "HandOver", "InternalError",
    "InvalidArgumentError", "IoError", "Obstacle", "OutOfMemoryError", "Path", "PathResult", "Policy",
    "SgrlError", "StaleHandleError", "Status", "StepInfo", "World", "status_string",
]
