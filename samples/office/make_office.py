#!/usr/bin/env python3
"""Generates the bundled 50 x 50 simplified office, office.tmj and office.tmx, from one layout.

Standard library only. Run from anywhere: python3 samples/office/make_office.py
Checks the design rules (see README.md) before writing and exits non-zero if one fails.
"""
import json
import math
import os
import sys

SIZE = 50
FLOOR, WALL, DESK, DOORWAY = 1, 2, 3, 4  # GIDs: tileset "office" tiles 0..3 at firstgid 1
COLLIDING_TILES = {1, 2}                 # local tile ids of WALL and DESK
ROBOT_RADIUS = 0.3
ALERT_THRESHOLD = 1.2                    # cells: free cells nearer than this to an obstacle are alert cells

# Tiled coordinates: x right, y DOWN from the top row (Tiled's own order).
structure = [[0] * SIZE for _ in range(SIZE)]
floor = [[FLOOR] * SIZE for _ in range(SIZE)]


def fill(grid, x0, y0, x1, y1, gid):
    """Inclusive rectangle."""
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            grid[y][x] = gid


def door(x0, y0, x1, y1):
    """Cuts an opening in the walls and marks it on the floor layer."""
    fill(structure, x0, y0, x1, y1, 0)
    fill(floor, x0, y0, x1, y1, DOORWAY)


# Outer walls.
fill(structure, 0, 0, SIZE - 1, 0, WALL)
fill(structure, 0, SIZE - 1, SIZE - 1, SIZE - 1, WALL)
fill(structure, 0, 0, 0, SIZE - 1, WALL)
fill(structure, SIZE - 1, 0, SIZE - 1, SIZE - 1, WALL)
# A cross of 5-wide corridors: horizontal rows 22..26, vertical columns 22..26.
fill(structure, 1, 21, 21, 21, WALL)    # north side of the horizontal corridor (west half)
fill(structure, 27, 21, 48, 21, WALL)   # (east half)
fill(structure, 1, 27, 21, 27, WALL)    # south side
fill(structure, 27, 27, 48, 27, WALL)
fill(structure, 21, 1, 21, 21, WALL)    # west side of the vertical corridor (north half)
fill(structure, 21, 27, 21, 48, WALL)   # (south half)
fill(structure, 27, 1, 27, 21, WALL)    # east side
fill(structure, 27, 27, 27, 48, WALL)
# North-west quadrant: two offices split by a wall.
fill(structure, 10, 1, 10, 20, WALL)
door(3, 21, 6, 21)        # office A -> corridor
door(14, 21, 17, 21)      # office B -> corridor
# North-east quadrant: open-plan office with a desk island, two doors.
fill(structure, 36, 8, 40, 12, DESK)
door(27, 8, 27, 11)       # -> vertical corridor
door(40, 21, 43, 21)      # -> horizontal corridor
# South-west quadrant: meeting room with a table, two doors.
fill(structure, 8, 36, 13, 40, DESK)
door(8, 27, 11, 27)       # -> horizontal corridor
door(21, 38, 21, 41)      # -> vertical corridor
# South-east quadrant: two labs split by a wall with a door between them.
fill(structure, 28, 38, 48, 38, WALL)
door(27, 31, 27, 34)      # upper lab -> vertical corridor
door(27, 42, 27, 45)      # lower lab -> vertical corridor
door(40, 38, 43, 38)      # upper lab <-> lower lab

# ---- design checks on the grid this map imports to ----------------------------------
blocked = [[structure[y][x] in (WALL, DESK) for x in range(SIZE)] for y in range(SIZE)]


def nearest_blocked_distance(x, y):
    """Distance from the centre of (x, y) to the nearest blocked centre; outside counts as blocked."""
    best = min(x + 1, y + 1, SIZE - x, SIZE - y)
    reach = 3
    for yy in range(max(0, y - reach), min(SIZE, y + reach + 1)):
        for xx in range(max(0, x - reach), min(SIZE, x + reach + 1)):
            if blocked[yy][xx]:
                best = min(best, math.hypot(xx - x, yy - y))
    return best


planning_blocked = [[blocked[y][x] or nearest_blocked_distance(x, y) < ALERT_THRESHOLD for x in range(SIZE)]
                    for y in range(SIZE)]


def components(open_cells):
    """8-connected components without corner cutting."""
    seen, count = set(), 0
    for start in open_cells:
        if start in seen:
            continue
        count += 1
        stack = [start]
        seen.add(start)
        while stack:
            x, y = stack.pop()
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    n = (x + dx, y + dy)
                    if n == (x, y) or n not in open_cells or n in seen:
                        continue
                    if dx and dy and ((x + dx, y) not in open_cells or (x, y + dy) not in open_cells):
                        continue
                    seen.add(n)
                    stack.append(n)
    return count


free_cells = {(x, y) for y in range(SIZE) for x in range(SIZE) if not planning_blocked[y][x]}
count = components(free_cells)
if count != 1:
    sys.exit(f"design check failed: the planning grid has {count} components, expected 1")


# ---- writers --------------------------------------------------------------------------
def flat(grid):
    return [gid for row in grid for gid in row]


def csv_rows(grid):
    return ",\n".join(",".join(str(g) for g in row) for row in grid)


def tileset_tiles():
    names = ["floor", "wall", "desk", "doorway"]
    return [{"id": i, "type": names[i],
             "properties": [{"name": "collision", "type": "bool", "value": i in COLLIDING_TILES}]}
            for i in range(4)]


def write_json(path):
    doc = {
        "type": "map", "version": "1.10", "tiledversion": "1.10.2", "orientation": "orthogonal",
        "renderorder": "right-down", "width": SIZE, "height": SIZE, "tilewidth": 16, "tileheight": 16,
        "infinite": False, "nextlayerid": 3, "nextobjectid": 1,
        # The office is the paper's course: it is baked with the paper's robot, not an NPC sized for tiles.
        "properties": [{"name": "sgrl_agent_size", "type": "string", "value": "paper"}],
        "tilesets": [{"firstgid": 1, "name": "office", "tilewidth": 16, "tileheight": 16, "tilecount": 4,
                      "columns": 4, "margin": 0, "spacing": 0, "tiles": tileset_tiles()}],
        "layers": [
            {"type": "tilelayer", "id": 1, "name": "floor", "width": SIZE, "height": SIZE, "x": 0, "y": 0,
             "opacity": 1, "visible": True, "data": "@@floor@@"},
            {"type": "tilelayer", "id": 2, "name": "structure", "width": SIZE, "height": SIZE, "x": 0, "y": 0,
             "opacity": 1, "visible": True, "data": "@@structure@@"},
        ],
    }
    # One map row per line keeps the file readable and diffable.
    text = json.dumps(doc, indent=1)
    for name, grid in (("floor", floor), ("structure", structure)):
        text = text.replace(f'"@@{name}@@"', "[\n" + csv_rows(grid) + "]")
    assert json.loads(text)["layers"][1]["data"] == flat(structure)
    with open(path, "w", newline="\n") as out:
        out.write(text + "\n")


def write_tmx(path):
    lines = ['<?xml version="1.0" encoding="UTF-8"?>',
             f'<map version="1.10" tiledversion="1.10.2" orientation="orthogonal" renderorder="right-down" '
             f'width="{SIZE}" height="{SIZE}" tilewidth="16" tileheight="16" infinite="0" nextlayerid="3" nextobjectid="1">',
             ' <properties>',
             '  <property name="sgrl_agent_size" value="paper"/>',
             ' </properties>',
             ' <tileset firstgid="1" name="office" tilewidth="16" tileheight="16" tilecount="4" columns="4">']
    for tile in tileset_tiles():
        value = "true" if tile["properties"][0]["value"] else "false"
        lines.append(f'  <tile id="{tile["id"]}" type="{tile["type"]}"><properties>'
                     f'<property name="collision" type="bool" value="{value}"/></properties></tile>')
    lines.append(' </tileset>')
    for layer_id, name, grid in ((1, "floor", floor), (2, "structure", structure)):
        lines.append(f' <layer id="{layer_id}" name="{name}" width="{SIZE}" height="{SIZE}">')
        lines.append('  <data encoding="csv">')
        lines.append(csv_rows(grid))
        lines.append('</data>')
        lines.append(' </layer>')
    lines.append('</map>')
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")


here = os.path.dirname(os.path.abspath(__file__))
write_json(os.path.join(here, "office.tmj"))
write_tmx(os.path.join(here, "office.tmx"))
print("blocked cells:", sum(map(sum, blocked)), "planning-grid free cells:", len(free_cells))
for y in range(SIZE):
    print("".join("#" if blocked[y][x] else ("+" if planning_blocked[y][x] else ".") for x in range(SIZE)))
