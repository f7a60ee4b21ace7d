#!/usr/bin/env python3
"""A crowd on a baked level, driven through the sgrl Python package (the C plugin).

Places N agents on random free cells (seeded), gives each a random reachable goal,
steps the world at 60 Hz until every agent has arrived, got stuck or the time is up,
and prints what happened. Nothing is drawn.

    SGRL_PLUGIN_LIBRARY=build/lib/libsgrl_plugin.so \\
        python3 plugin/python/examples/crowd.py build/demo/office.nav --agents 20
"""

import argparse
import collections
import random
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # the package beside this folder
import sgrl  # noqa: E402


def free_points(world, rng, count, spacing, extent):
    """count points whose cells are free on the level and that are spacing apart: a
    point is free when a path query from it finds its own cell unsnapped."""
    points = []
    for _ in range(count * 200):
        if len(points) == count:
            break
        point = (rng.randrange(extent) + 0.5, rng.randrange(extent) + 0.5)
        if any(abs(point[0] - p[0]) < spacing and abs(point[1] - p[1]) < spacing for p in points):
            continue
        probe = world.find_path(point, point)
        if probe.found and not probe.start_snapped:
            points.append(point)
    return points


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("level", help="a baked level (.nav), e.g. build/demo/office.nav")
    parser.add_argument("--agents", type=int, default=20, help="crowd size, 1 to 500 (20)")
    parser.add_argument("--seconds", type=float, default=300.0, help="simulated time limit, s (300)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the starts and goals (1)")
    parser.add_argument("--extent", type=int, default=50, help="starts and goals in [0, extent) world units (50)")
    args = parser.parse_args()

    rng = random.Random(args.seed)
    with sgrl.World(args.level, stagger_decisions=True) as world:
        starts = free_points(world, rng, args.agents, 1.0, args.extent)
        goals = free_points(world, rng, args.agents, 1.0, args.extent)
        crowd = []
        for i, (start, goal) in enumerate(zip(starts, goals)):
            npc = world.add_agent(*start, theta=rng.uniform(-3.14, 3.14), user_data=i, lane_offset=0.3)
            npc.set_goal(*goal)
            crowd.append(npc)
        print(f"{len(crowd)} agents on {args.level}", file=sys.stderr)

        events = collections.Counter()
        wall = time.perf_counter()
        frames = int(args.seconds * 60)
        for frame in range(frames):
            world.step(1 / 60)
            events.update(event.kind.name.lower() for event in world.events())
            if all(npc.state().status != sgrl.AgentStatus.MOVING for npc in crowd):
                break
            if frame % 600 == 0:  # progress every 10 simulated seconds
                moving = sum(npc.state().status == sgrl.AgentStatus.MOVING for npc in crowd)
                print(f"t={world.step_info().simulated_seconds:6.1f} s  {moving} moving", file=sys.stderr)
        wall = time.perf_counter() - wall

        statuses = collections.Counter(npc.state().status.name.lower() for npc in crowd)
        simulated = world.step_info().simulated_seconds
        print(f"after {simulated:.1f} s simulated ({wall:.2f} s wall): " +
              ", ".join(f"{name} {count}" for name, count in sorted(statuses.items())))
        print("events: " + ", ".join(f"{name} {count}" for name, count in sorted(events.items())))
        return 0 if statuses.get("arrived", 0) > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
