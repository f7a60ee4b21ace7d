#!/usr/bin/env python3
"""Writes forest.tmj and forest-tiles.tmj: a 24 x 14 map of 16 px tiles whose collision is
drawn in Tiled's collision editor (shapes on the tileset's tiles), for the pictures of
docs/importing-maps.md. Run from anywhere.

Layers: Ground (grass everywhere, no shapes) and Trees (props with shapes, some flipped).
forest-tiles.tmj is the same map with a tileset without shapes, so that
`--collision-layer Trees` draws every Trees tile as a wall: the map's own tiles.
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
W, H = 24, 14
H_FLIP, V_FLIP, D_FLIP = 0x80000000, 0x40000000, 0x20000000


def rect(i, x, y, w, h, rotation=0):
    return {"id": i, "x": x, "y": y, "width": w, "height": h, "rotation": rotation}


# Tiles of the "forest" tileset (16 x 16): local id -> shapes (pixels of the tile).
SHAPES = {
    1: [dict(rect(1, 3, 3, 10, 10), ellipse=True)],                         # bush: a circle
    2: [rect(1, 0, 0, 16, 6)],                                              # fence: the top 6 px
    3: [{"id": 1, "x": 0, "y": 0, "polygon": [{"x": 0, "y": 0}, {"x": 16, "y": 0}, {"x": 0, "y": 16}]}],
    4: [rect(1, 6, 1, 4, 14)],                                              # post: a thin upright bar
    5: [rect(1, 2, 5, 14, 6, 35)],                                          # log, rotated 35 degrees
}
BIG_TREE = {0: [dict(rect(1, 8, 8, 16, 20), ellipse=True)]}  # 32 x 32 tree: its trunk and crown base


def tilesets(with_shapes):
    def tiles(shapes):
        return [{"id": i, "objectgroup": {"type": "objectgroup", "objects": s}} for i, s in shapes.items()] \
            if with_shapes else []
    return [{"firstgid": 1, "name": "forest", "tilewidth": 16, "tileheight": 16, "tilecount": 8, "columns": 8,
             "image": "forest.png", "imagewidth": 128, "imageheight": 16, "tiles": tiles(SHAPES)},
            {"firstgid": 9, "name": "trees", "tilewidth": 32, "tileheight": 32, "tilecount": 1, "columns": 1,
             "image": "tree.png", "imagewidth": 32, "imageheight": 32, "tiles": tiles(BIG_TREE)}]


def trees_layer():
    g = [0] * (W * H)

    def put(x, y, gid):
        g[y * W + x] = gid
    for x in range(1, 23):  # a fence along the top, its shapes on the tiles' top edges
        put(x, 1, 3)
    for x in range(1, 23):  # and along the bottom, flipped vertically: shapes on the bottom edges
        put(x, 12, 3 | V_FLIP)
    for y in range(2, 12):  # posts down both sides, the right ones flipped horizontally
        put(1, y, 5)
        put(22, y, 5 | H_FLIP)
    for y in range(2, 12):  # a hedge of bushes across the middle, with a one-tile gap at row 7
        if y != 7:
            put(11, y, 2)
    for x, y, flip in [(4, 4, 0), (7, 4, H_FLIP), (4, 9, V_FLIP), (7, 9, H_FLIP | V_FLIP)]:
        put(x, y, 4 | flip)  # triangles in four orientations
    for x, y, flip in [(15, 3, 0), (18, 5, D_FLIP), (15, 9, H_FLIP | D_FLIP)]:
        put(x, y, 6 | flip)  # logs, the diagonal flip turning them a quarter
    for x, y in [(19, 9), (14, 6)]:
        put(x, y, 9)  # 32 x 32 trees, drawn up and right from their cell
    return g


def write(name, with_shapes):
    root = {"type": "map", "version": "1.10", "orientation": "orthogonal", "renderorder": "right-down",
            "width": W, "height": H, "tilewidth": 16, "tileheight": 16, "infinite": False,
            "tilesets": tilesets(with_shapes),
            "layers": [{"type": "tilelayer", "id": 1, "name": "Ground", "width": W, "height": H,
                        "data": [1] * (W * H)},
                       {"type": "tilelayer", "id": 2, "name": "Trees", "width": W, "height": H,
                        "data": trees_layer()}]}
    with open(os.path.join(HERE, name), "w") as f:
        json.dump(root, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    write("forest.tmj", True)
    write("forest-tiles.tmj", False)
