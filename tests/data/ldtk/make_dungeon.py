#!/usr/bin/env python3
"""Writes dungeon.ldtk and dungeon/Cellar.ldtkl: a small LDtk 1.5 project made for the tests.

Level "Entrance" (20 x 12 cells, in the project file) and level "Cellar" (12 x 8 cells, in
its own file, as LDtk saves a project with "Save levels to separate files"). Each level has
an IntGrid layer "Collisions" (values 1 walls, 2 water, 3 ladder; auto-layer tiles drawn
from it), an AutoLayer "Shading" drawn from it, and an Entities layer. Run from anywhere.
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))

ENTRANCE = [  # rows from the top: # walls, ~ water, H ladder, . floor
    "####################",
    "#.........#........#",
    "#.........#..~~~...#",
    "#.........#..~~~...#",
    "#..H......#........#",
    "#..................#",
    "#.........#........#",
    "#.........#####.####",
    "#.........#........#",
    "#.........#........#",
    "#.........#........#",
    "####################",
]
CELLAR = [
    "############",
    "#..........#",
    "#.##....##.#",
    "#.##....##.#",
    "#..........#",
    "#....~~....#",
    "#H.........#",
    "############",
]
VALUES = {".": 0, "#": 1, "~": 2, "H": 3}


def layer(identifier, kind, uid, rows, csv=None, auto=False):
    width, height = len(rows[0]), len(rows)
    return {"__identifier": identifier, "__type": kind, "__cWid": width, "__cHei": height, "__gridSize": 16,
            "__pxTotalOffsetX": 0, "__pxTotalOffsetY": 0, "__tilesetDefUid": None, "layerDefUid": uid,
            "levelId": 0, "pxOffsetX": 0, "pxOffsetY": 0, "visible": True, "intGridCsv": csv or [],
            "autoLayerTiles": [{"px": [16 * (i % width), 16 * (i // width)], "src": [0, 0], "f": 0, "t": 0,
                                "d": [0, i]} for i, v in enumerate(csv or []) if v == 1] if auto else [],
            "gridTiles": [], "entityInstances": []}


def level(identifier, uid, rows, external):
    csv = [VALUES[c] for row in rows for c in row]
    entry = {"identifier": identifier, "iid": "iid-" + identifier.lower(), "uid": uid, "worldX": 0,
             "worldY": 0, "pxWid": 16 * len(rows[0]), "pxHei": 16 * len(rows), "externalRelPath": None,
             "layerInstances": [layer("Entities", "Entities", 3, rows), layer("Shading", "AutoLayer", 2, rows),
                                layer("Collisions", "IntGrid", 1, rows, csv, auto=True)]}
    if not external:
        return entry, None
    summary = dict(entry, layerInstances=None, externalRelPath="dungeon/%s.ldtkl" % identifier)
    return summary, entry


def main():
    defs = {"layers": [
        {"identifier": "Entities", "type": "Entities", "uid": 3, "gridSize": 16, "intGridValues": [],
         "autoSourceLayerDefUid": None},
        {"identifier": "Shading", "type": "AutoLayer", "uid": 2, "gridSize": 16, "intGridValues": [],
         "autoSourceLayerDefUid": 1},
        {"identifier": "Collisions", "type": "IntGrid", "uid": 1, "gridSize": 16, "autoSourceLayerDefUid": None,
         "intGridValues": [{"value": 1, "identifier": "walls", "color": "#000000"},
                           {"value": 2, "identifier": "water", "color": "#3060FF"},
                           {"value": 3, "identifier": "ladder", "color": "#C08040"}]}],
        "entities": [], "tilesets": [], "enums": [], "externalEnums": [], "levelFields": []}
    entrance, _ = level("Entrance", 0, ENTRANCE, external=False)
    cellar, cellar_file = level("Cellar", 1, CELLAR, external=True)
    project = {"__header__": {"fileType": "LDtk Project JSON", "app": "LDtk", "doc": "https://ldtk.io/json"},
               "jsonVersion": "1.5.3", "externalLevels": True, "defs": defs, "levels": [entrance, cellar],
               "worlds": []}
    with open(os.path.join(HERE, "dungeon.ldtk"), "w") as f:
        json.dump(project, f, indent=1)
        f.write("\n")
    os.makedirs(os.path.join(HERE, "dungeon"), exist_ok=True)
    with open(os.path.join(HERE, "dungeon", "Cellar.ldtkl"), "w") as f:
        json.dump(cellar_file, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
