#!/usr/bin/env python3
"""Writes the hand-made fuzz seeds under tests/fuzz/corpus/<loader>/ (seed-*.*).

Seeds are small (< 4 KB) valid and near-valid inputs of every format and encoding the
loaders accept, so libFuzzer starts from deep inside each parser. Inputs the fuzzers
found later are kept as found-*.* files and are not touched by this script.
Needs only the Python standard library and the `zstd` command (for zstd seeds).
Run from anywhere: python3 tests/fuzz/make_seeds.py
"""
import base64
import gzip
import json
import os
import struct
import subprocess
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def write(loader, name, data):
    folder = os.path.join(ROOT, loader)
    os.makedirs(folder, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    assert len(data) < 4096, (loader, name, len(data))
    with open(os.path.join(folder, "seed-" + name), "wb") as f:
        f.write(data)


def zstd_compress(raw):
    return subprocess.run(["zstd", "-q", "-c", "-19"], input=raw, check=True, capture_output=True).stdout


# --- MovingAI .map -------------------------------------------------------------------
def movingai():
    rows = ["@@@@@", "@..G@", "@TSW@", "@O..@"]
    header = "type octile\nheight 4\nwidth 5\nmap\n"
    write("movingai", "small-lf.map", header + "\n".join(rows) + "\n")
    write("movingai", "small-crlf.map", (header + "\n".join(rows) + "\n").replace("\n", "\r\n"))
    write("movingai", "trailing-blank.map", "\n" + header + "\n".join(rows) + "\n\n  \n\t\n")
    write("movingai", "no-final-newline.map", "type octile\nwidth 3\nheight 1\nmap\n.@.")
    write("movingai", "bad-terrain.map", header + "@@@@@\n@.x.@\n@...@\n@@@@@\n")
    write("movingai", "short-row.map", header + "@@@@@\n@..@\n@...@\n@@@@@\n")
    write("movingai", "too-large.map", "type octile\nheight 100000\nwidth 100000\nmap\n")


# --- MovingAI .scen ------------------------------------------------------------------
def scen():
    write("scen", "tabs-8-decimals.scen",
          "version 1\n0\tBoston_0_512.map\t512\t512\t344\t85\t343\t85\t1.00000000\n"
          "0\tBoston_0_512.map\t512\t512\t200\t457\t198\t455\t2.82842712\n")
    write("scen", "six-significant.scen",
          "version 1\n0\tmaps/dao/den520d.map\t256\t257\t10\t139\t10\t141\t2\n"
          "0\tmaps/dao/den520d.map\t256\t257\t100\t163\t98\t165\t2.82843\n")
    write("scen", "v1.0-spaces.scen",
          "version 1.0\n61 maps/bgmaps/AR0011SR.map 512 512 210 395 87 201 244.95\n"
          "33 maps/bgmaps/AR0011SR.map 512 512 244 370 359 376 132.40\n")
    write("scen", "crlf-unreachable.scen",
          "version 1\r\n0\trmtst01.map\t182\t50\t1\t23\t3\t22\t2.41421\r\n"
          "0\trmtst01.map\t182\t50\t5\t5\t170\t40\t0\r\n0\trmtst01.map\t182\t50\t7\t7\t7\t7\t0\r\n\r\n")
    write("scen", "wrong-field-count.scen", "version 1\n0\tx.map\t4\t4\t0\t0\t1\n")
    write("scen", "outside-map.scen", "version 1\n0\tx.map\t4\t4\t0\t0\t4\t1\t3.0\n")
    write("scen", "bad-header.scen", "version 2\n")


# --- ROS map_server YAML (fuzz_ros_yaml also checks the flat YAML parser) -------------
def yaml():
    seeds = {
        "willow.yaml": "image: willow-2010-02-18-0.10.pgm\nresolution: 0.100000\n"
                       "origin: [0.000000, 0.000000, 0.000000]\nnegate: 0\noccupied_thresh: 0.65\n"
                       "free_thresh: 0.196\n",
        "comments.yaml": "# leading comment\n---\nimage: map.pgm # trailing comment\nresolution: 0.05\n"
                         "origin: [-1.5, 2.25, 0.0]\nnegate: 1\noccupied_thresh: 0.9\nfree_thresh: 0.1\n"
                         "mode: scale\n",
        "quoted-multiline.yaml": "image: \"maps/a b.png\"\nresolution: '0.5'\norigin: [1,\n  2,\n  0]\n"
                                 "negate: false\noccupied_thresh: 1\nfree_thresh: 0\nmode: raw\n",
        "crlf.yaml": "image: m.bmp\r\nresolution: 1e-2\r\norigin: [0, 0, 0]\r\noccupied_thresh: 0.5\r\n"
                     "free_thresh: 0.5\r\nmode: Trinary\r\n",
        "nested.yaml": "image: m.pgm\norigin:\n  x: 0\n  y: 0\n",
        "yaw.yaml": "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 1.57]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n",
        "thresholds-swapped.yaml": "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.1\n"
                                   "free_thresh: 0.9\n",
        "unclosed-list.yaml": "image: m.pgm\norigin: [0, 0,\n0\nresolution: 1\n",
        "duplicate-key.yaml": "image: a.pgm\nimage: b.pgm\n",
    }
    for name, text in seeds.items():
        write("ros_yaml", name, text)
    write("ros_yaml", "anchors.yaml", "a: &x 1\nb: *x\nc: {d: 1}\ne: |\n  text\n")
    write("ros_yaml", "empty-list.yaml", "a: []\nb: ['q', \"r\"]\n")


# --- Images --------------------------------------------------------------------------
def png(width, height, colour_type, bit_depth, rows, palette=None):
    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))

    raw = b"".join(b"\x00" + bytes(row) for row in rows)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0))
    if palette:
        data += chunk(b"PLTE", bytes(palette))
    return data + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def bmp(width, height, bits, pixel_rows, palette=b"", top_down=False):
    stride = (width * bits + 31) // 32 * 4
    raster = b"".join(bytes(row).ljust(stride, b"\x00") for row in pixel_rows)
    offset = 14 + 40 + len(palette)
    info = struct.pack("<IiiHHIIiiII", 40, width, -height if top_down else height, 1, bits, 0, len(raster),
                       2835, 2835, len(palette) // 4, 0)
    return b"BM" + struct.pack("<IHHI", offset + len(raster), 0, 0, offset) + info + palette + raster


def images():
    grey = [[(x * 50 + y * 30) % 256 for x in range(6)] for y in range(5)]
    write("image", "grey.pgm", b"P5\n6 5\n255\n" + bytes(sum(grey, [])))
    write("image", "comment.pgm", b"P5 # comment\n3 2\n# another\n255\n" + bytes([0, 128, 255, 255, 128, 0]))
    write("image", "rgb.ppm", b"P6\n3 2\n255\n" + bytes(range(0, 18 * 10, 10)))
    write("image", "sixteen-bit.pgm", b"P5\n2 2\n65535\n" + bytes([0, 0, 255, 255, 128, 0, 0, 128]))
    write("image", "truncated.pgm", b"P5\n6 5\n255\n" + bytes(10))
    write("image", "grey.png", png(6, 5, 0, 8, grey))
    write("image", "rgba.png", png(3, 3, 6, 8, [[v for x in range(3) for v in (x * 80, y * 80, 40, 255 - x * 60)]
                                                for y in range(3)]))
    write("image", "grey-alpha.png", png(2, 2, 4, 8, [[0, 255, 255, 0], [128, 128, 64, 255]]))
    write("image", "palette.png", png(4, 2, 3, 8, [[0, 1, 2, 1], [2, 1, 0, 0]], palette=[0, 0, 0, 255, 255, 255, 90, 90, 90]))
    write("image", "one-bit.png", png(8, 2, 0, 1, [[0b10110010], [0b01001101]]))
    rgb_rows = [[v for x in range(5) for v in (x * 60, y * 100, 30)] for y in range(3)]
    write("image", "rgb24.bmp", bmp(5, 3, 24, rgb_rows))
    write("image", "top-down.bmp", bmp(5, 3, 24, rgb_rows, top_down=True))
    write("image", "argb32.bmp", bmp(2, 2, 32, [[10, 20, 30, 255, 200, 210, 220, 0], [0, 0, 0, 255, 255, 255, 255, 255]]))
    write("image", "palette8.bmp", bmp(3, 2, 8, [[0, 1, 2], [2, 1, 0]], palette=bytes([0, 0, 0, 0, 255, 255, 255, 0, 128, 128, 128, 0])))
    write("image", "truncated.bmp", bmp(5, 3, 24, rgb_rows)[:-20])


# --- Tiled ---------------------------------------------------------------------------
GIDS = [1, 2, 0, 0, 3, 0x80000002, 2, 0, 0, 1, 0x40000003, 2]  # 4 x 3, two carry flip flags


def packed(gids, compression):
    raw = b"".join(struct.pack("<I", g) for g in gids)
    if compression == "zlib":
        raw = zlib.compress(raw, 9)
    elif compression == "gzip":
        raw = gzip.compress(raw, 9, mtime=0)
    elif compression == "zstd":
        raw = zstd_compress(raw)
    return base64.b64encode(raw).decode("ascii")


def json_tileset(firstgid=1):
    return {"firstgid": firstgid, "name": "t", "tilecount": 4, "columns": 4,
            "tiles": [{"id": 1, "properties": [{"name": "collision", "type": "bool", "value": True}]},
                      {"id": 2, "properties": [{"name": "collision", "type": "bool", "value": False}]}]}


def json_map(layers, infinite=False, tilesets=None):
    root = {"type": "map", "orientation": "orthogonal", "infinite": infinite, "tilewidth": 16, "tileheight": 16,
            "tilesets": [json_tileset()] if tilesets is None else tilesets, "layers": layers}
    if not infinite:
        root.update(width=4, height=3)
    return json.dumps(root, separators=(",", ":"))


def json_layer(name="ground", compression=None, gids=GIDS, **extra):
    layer = {"type": "tilelayer", "name": name, "width": 4, "height": 3}
    if compression is None:
        layer["data"] = gids
    else:
        layer.update(encoding="base64", data=packed(gids, compression))
        if compression:
            layer["compression"] = compression
    layer.update(extra)
    return layer


def tiled_json():
    write("tiled_json", "csv-array.tmj", json_map([json_layer()]))
    for compression in ["zlib", "zstd"]:  # raw base64 and gzip: see the tiled_data seeds
        write("tiled_json", "base64-%s.tmj" % (compression or "raw"), json_map([json_layer(compression=compression)]))
    chunks = [{"x": -4, "y": -2, "width": 4, "height": 3, "encoding": "base64", "data": packed(GIDS, "zlib")},
              {"x": 0, "y": 1, "width": 4, "height": 3, "data": GIDS}]
    write("tiled_json", "infinite-chunks.tmj",
          json_map([{"type": "tilelayer", "name": "floor", "encoding": "base64", "compression": "zlib",
                     "chunks": [chunks[0]]},
                    {"type": "tilelayer", "name": "walls", "chunks": [chunks[1]]}], infinite=True))
    write("tiled_json", "groups.tmj", json_map([
        json_layer("floor"), {"type": "objectgroup", "name": "objects", "objects": []},
        {"type": "imagelayer", "name": "bg", "image": "bg.png"},
        {"type": "group", "name": "g", "properties": [{"name": "collision", "type": "bool", "value": True}],
         "layers": [{"type": "group", "name": "inner", "layers": [json_layer("deep")]}]}]))
    write("tiled_json", "walls-layer.tmj", json_map([json_layer("floor"), json_layer("Walls", gids=[0] * 11 + [5])]))
    write("tiled_json", "old-properties.tmj", json_map(
        [json_layer("floor", properties={"collision": "true"})],
        tilesets=[{"firstgid": 1, "tileproperties": {"0": {"collision": 1}, "2": {"collision": "false"}}}]))
    write("tiled_json", "external-tileset.tmj",
          json_map([json_layer()], tilesets=[{"firstgid": 1, "source": "missing.tsj"}]))
    write("tiled_json", "tileset-document.tsj", json.dumps(json_tileset()))
    write("tiled_json", "wrong-size-layer.tmj", json_map([json_layer(gids=GIDS[:-1])]))
    objects = [{"id": 1, "name": "wall", "x": 0, "y": 0, "width": 30, "height": 12},
               {"id": 2, "name": "", "type": "wall", "x": 4, "y": 18, "width": 10, "height": 4, "rotation": 35},
               {"id": 3, "name": "rock", "x": 50, "y": 30, "polygon": [{"x": 0, "y": 0}, {"x": 6, "y": 2},
                                                                      {"x": 2, "y": 5}, {"x": 3, "y": 2}]},
               {"id": 4, "name": "pond", "x": 2, "y": 34, "width": 8, "height": 8, "ellipse": True},
               {"id": 5, "name": "player", "x": 30, "y": 40, "point": True},
               {"id": 6, "name": "path", "x": 0, "y": 0, "polyline": [{"x": 0, "y": 0}, {"x": 60, "y": 40}]}]
    write("tiled_json", "object-layer.tmj", json_map([
        json_layer("Ground", gids=[1] * 12),
        {"type": "group", "name": "g", "offsetx": 2.5, "offsety": -1,
         "layers": [{"type": "objectgroup", "name": "Collision", "offsetx": 1, "offsety": 0.5, "objects": objects}]}]))
    shapes = {"firstgid": 1, "name": "props", "tilewidth": 16, "tileheight": 16, "tilecount": 4, "columns": 4,
              "tileoffset": {"x": 2, "y": -1},
              "tiles": [{"id": 1, "objectgroup": {"type": "objectgroup", "objects": [
                            {"id": 1, "x": 0, "y": 0, "width": 16, "height": 8},
                            {"id": 2, "x": 8, "y": 2, "width": 10, "height": 4, "rotation": 30}]}},
                        {"id": 2, "imagewidth": 32, "imageheight": 32, "objectgroup": {"objects": [
                            {"id": 1, "x": 4, "y": 4, "width": 12, "height": 12, "ellipse": True},
                            {"id": 2, "x": 0, "y": 0, "polygon": [{"x": 0, "y": 0}, {"x": 20, "y": 0},
                                                                  {"x": 0, "y": 20}]}]}}]}
    flipped = [2, 0x80000002, 0x40000003, 0x20000002, 0, 0xE0000003, 0, 1, 3, 0, 0, 0xA0000002]
    write("tiled_json", "tile-shapes.tmj", json_map([json_layer("Ground", gids=[1] * 12),
                                                     json_layer("Trees", gids=flipped)], tilesets=[shapes]))


def tmx_tileset():
    return ('<tileset firstgid="1" name="t" tilewidth="16" tileheight="16" tilecount="4" columns="4">'
            '<tile id="1"><properties><property name="collision" type="bool" value="true"/></properties></tile>'
            '<tile id="3"><properties><property name="collision">1</property></properties></tile></tileset>')


def tmx_map(body, infinite=False, tileset=None):
    size = '' if infinite else ' width="4" height="3"'
    return ('<?xml version="1.0" encoding="UTF-8"?>\n<map version="1.10" orientation="orthogonal" '
            'renderorder="right-down"%s tilewidth="16" tileheight="16" infinite="%d">\n%s\n%s\n</map>\n'
            % (size, 1 if infinite else 0, tmx_tileset() if tileset is None else tileset, body))


def tmx_layer(name="ground", encoding="csv", compression="", gids=GIDS, extra=""):
    if encoding == "csv":
        data = '<data encoding="csv">\n%s\n</data>' % ",".join(str(g) for g in gids)
    elif encoding == "xml":
        data = "<data>%s</data>" % "".join('<tile gid="%d"/>' % g if g else "<tile/>" for g in gids)
    else:
        attrs = ' compression="%s"' % compression if compression else ""
        data = '<data encoding="base64"%s>\n   %s\n  </data>' % (attrs, packed(gids, compression))
    return '<layer id="1" name="%s" width="4" height="3">%s%s</layer>' % (name, extra, data)


def tiled_tmx():
    write("tiled_tmx", "csv.tmx", tmx_map(tmx_layer()))
    write("tiled_tmx", "xml-tiles.tmx", tmx_map(tmx_layer(encoding="xml")))
    for compression in ["zlib", "zstd"]:
        write("tiled_tmx", "base64-%s.tmx" % (compression or "raw"),
              tmx_map(tmx_layer(encoding="base64", compression=compression)))
    chunk_csv = ",".join(str(g) for g in GIDS)
    write("tiled_tmx", "infinite-chunks.tmx", tmx_map(
        '<layer name="floor" width="4" height="3"><data encoding="csv">'
        '<chunk x="-4" y="-2" width="4" height="3">%s</chunk>'
        '<chunk x="0" y="1" width="4" height="3">%s</chunk></data></layer>' % (chunk_csv, chunk_csv), infinite=True))
    write("tiled_tmx", "groups.tmx", tmx_map(
        tmx_layer("floor") + '<objectgroup name="o"/><group name="g"><properties>'
        '<property name="collision" type="bool" value="true"/></properties><group name="inner">%s</group></group>'
        % tmx_layer("deep")))
    write("tiled_tmx", "walls-layer.tmx", tmx_map(tmx_layer("floor") + tmx_layer("WALLS", gids=[0] * 11 + [5])))
    write("tiled_tmx", "external-tileset.tmx", tmx_map(tmx_layer(), tileset='<tileset firstgid="1" source="missing.tsx"/>'))
    write("tiled_tmx", "tileset-document.tsx", '<?xml version="1.0"?>\n' + tmx_tileset().replace(' firstgid="1"', ""))
    write("tiled_tmx", "entities.tmx", tmx_map(tmx_layer("&lt;&#65;&amp;&gt;")))
    write("tiled_tmx", "object-layer.tmx", tmx_map(
        tmx_layer("Ground", gids=[1] * 12) +
        '<group name="g" offsetx="2.5" offsety="-1"><objectgroup name="Walls" offsetx="1" offsety="0.5">'
        '<object id="1" name="wall" x="0" y="0" width="30" height="12"/>'
        '<object id="2" type="wall" x="4" y="18" width="10" height="4" rotation="35"/>'
        '<object id="3" name="rock" x="50" y="30"><polygon points="0,0 6,2 2,5 3,2"/></object>'
        '<object id="4" name="pond" x="2" y="34" width="8" height="8"><ellipse/></object>'
        '<object id="5" name="player" x="30" y="40"><point/></object>'
        '<object id="6" name="path" x="0" y="0"><polyline points="0,0 60,40"/></object>'
        '</objectgroup></group>'))
    shapes = ('<tileset firstgid="1" name="props" tilewidth="16" tileheight="16" tilecount="4" columns="4">'
              '<tileoffset x="2" y="-1"/>'
              '<tile id="1"><objectgroup draworder="index"><object id="1" x="0" y="0" width="16" height="8"/>'
              '<object id="2" x="8" y="2" width="10" height="4" rotation="30"/></objectgroup></tile>'
              '<tile id="2"><image width="32" height="32" source="tree.png"/><objectgroup>'
              '<object id="1" x="4" y="4" width="12" height="12"><ellipse/></object>'
              '<object id="2" x="0" y="0"><polygon points="0,0 20,0 0,20"/></object></objectgroup></tile></tileset>')
    flipped = [2, 0x80000002, 0x40000003, 0x20000002, 0, 0xE0000003, 0, 1, 3, 0, 0, 0xA0000002]
    write("tiled_tmx", "tile-shapes.tmx", tmx_map(tmx_layer("Ground", gids=[1] * 12) +
                                                  tmx_layer("Trees", gids=flipped), tileset=shapes))


# --- LDtk projects (.ldtk) ---------------------------------------------------------------
def ldtk_layer(identifier, kind, uid, csv=None, auto_tiles=False):
    layer = {"__identifier": identifier, "__type": kind, "__cWid": 4, "__cHei": 3, "__gridSize": 16,
             "layerDefUid": uid, "pxOffsetX": 0, "pxOffsetY": 0, "visible": True,
             "intGridCsv": csv or [], "autoLayerTiles": [], "gridTiles": [], "entityInstances": []}
    if auto_tiles:
        layer["autoLayerTiles"] = [{"px": [0, 0], "src": [16, 0], "f": 0, "t": 1, "d": [0, 0]}]
    return layer


def ldtk_project(levels, external=False, worlds=False):
    defs = {"layers": [
        {"identifier": "Collisions", "type": "IntGrid", "uid": 1, "gridSize": 16, "autoSourceLayerDefUid": None,
         "intGridValues": [{"value": 1, "identifier": "walls"}, {"value": 2, "identifier": "water"}]},
        {"identifier": "Shading", "type": "AutoLayer", "uid": 2, "gridSize": 16, "autoSourceLayerDefUid": 1,
         "intGridValues": []}], "entities": [], "tilesets": []}
    root = {"__header__": {"fileType": "LDtk Project JSON"}, "jsonVersion": "1.5.3", "externalLevels": external,
            "defs": defs, "levels": [] if worlds else levels, "worlds": []}
    if worlds:
        root["worlds"] = [{"identifier": "World", "iid": "w", "levels": levels}]
    return json.dumps(root, separators=(",", ":"))


def ldtk_level(identifier, csv, layers=None):
    return {"identifier": identifier, "iid": "iid-" + identifier, "uid": 0, "pxWid": 64, "pxHei": 48,
            "externalRelPath": None,
            "layerInstances": layers if layers is not None else [
                ldtk_layer("Entities", "Entities", 4), ldtk_layer("Shading", "AutoLayer", 2),
                ldtk_layer("Collisions", "IntGrid", 1, csv, auto_tiles=True)]}


def ldtk():
    csv = [1, 1, 1, 1, 1, 0, 2, 1, 1, 0, 0, 1]
    write("ldtk", "one-level.ldtk", ldtk_project([ldtk_level("Level_0", csv)]))
    write("ldtk", "three-levels.ldtk", ldtk_project([ldtk_level("A", csv), ldtk_level("B", csv[::-1]),
                                                     ldtk_level("fuzz-no-such-level", csv)]))
    write("ldtk", "worlds.ldtk", ldtk_project([ldtk_level("Level_0", csv)], worlds=True))
    external = ldtk_level("Level_0", csv)
    external.update(layerInstances=None, externalRelPath="proj/Level_0.ldtkl")
    write("ldtk", "external-level.ldtk", ldtk_project([external], external=True))
    escaping = dict(external, externalRelPath="../../etc/Level_0.ldtkl")
    write("ldtk", "escaping-level.ldtk", ldtk_project([escaping], external=True))
    two_grids = [ldtk_layer("Hazards", "IntGrid", 5, [0] * 11 + [1]), ldtk_layer("Ground", "IntGrid", 1, csv)]
    write("ldtk", "two-intgrids.ldtk", ldtk_project([ldtk_level("Level_0", csv, two_grids)]))
    write("ldtk", "all-walls.ldtk", ldtk_project([ldtk_level("Level_0", [1] * 12)]))
    write("ldtk", "short-csv.ldtk", ldtk_project([ldtk_level("Level_0", csv[:-1])]))


# --- Tiled layer data, raw (fuzz_tiled_data's input layout) ---------------------------
def tiled_data():
    def seed(name, encoding, compression, count, text):
        write("tiled_data", name, bytes([encoding, compression, count & 0xFF, count >> 8]) + text.encode("ascii"))

    # count byte pair n encodes n + 1 tiles
    seed("csv.bin", 0, 0, len(GIDS) - 1, ",".join(str(g) for g in GIDS))
    seed("csv-trailing-comma.bin", 0, 0, 2, "1,\n2,\n3,\n")
    seed("csv-overflow.bin", 0, 0, 0, "4294967296")
    seed("base64-raw.bin", 1, 0, len(GIDS) - 1, packed(GIDS, ""))
    seed("base64-zlib.bin", 1, 1, len(GIDS) - 1, packed(GIDS, "zlib"))
    seed("base64-gzip.bin", 1, 2, len(GIDS) - 1, packed(GIDS, "gzip"))
    seed("base64-zstd.bin", 1, 3, len(GIDS) - 1, packed(GIDS, "zstd"))
    seed("zlib-long.bin", 1, 1, 1023, packed([7] * 1024, "zlib"))
    text = packed([1, 2], "")
    seed("base64-spaces.bin", 1, 0, 1, " %s\n  %s\t%s " % (text[:4], text[4:8], text[8:]))


# --- Policy files (sgrl-policy JSON) -------------------------------------------------
def policy_json():
    policies = os.path.join(os.path.dirname(ROOT), "..", "..", "samples", "policies")
    with open(os.path.join(policies, "sa.json"), encoding="utf-8") as f:
        sa_text = f.read()
    write("policy_json", "sa.json", sa_text)
    with open(os.path.join(policies, "oa.json"), encoding="utf-8") as f:
        oa = json.load(f)
    # The bundled OA policy is too large for a seed: 3 significant digits, no training block.
    oa.pop("training", None)
    oa["weights"] = [[float("%.3g" % w) for w in block] for block in oa["weights"]]
    write("policy_json", "oa-compact.json", json.dumps(oa, separators=(",", ":")))
    sa = json.loads(sa_text)

    def variant(name, change):
        doc = json.loads(sa_text)
        change(doc)
        write("policy_json", name, json.dumps(doc, separators=(",", ":")))

    variant("no-training.json", lambda d: d.pop("training"))
    variant("version-2.json", lambda d: d.update(version=2))
    variant("unknown-field.json", lambda d: d.update(wieghts=[]))
    variant("short-block.json", lambda d: d["weights"][1].pop())
    variant("order-60.json", lambda d: d["basis"].update(order=60))
    variant("mdp-oa-with-sa-basis.json", lambda d: d.update(mdp="oa"))
    variant("negative-seed.json", lambda d: d["training"].update(seed=-1))
    variant("string-weight.json", lambda d: d["weights"][0].__setitem__(3, "1.5"))
    variant("zero-scale.json", lambda d: d["basis"]["inputs"][0].update(scale=0))
    variant("extra-feature.json", lambda d: d["basis"].update(extra_features=["previous_action_left"]))
    text = json.dumps(sa, separators=(",", ":"))
    write("policy_json", "huge-number.json", text.replace(str(sa["weights"][0][0]), "1e999", 1))
    write("policy_json", "truncated.json", text[: len(text) // 2])
    write("policy_json", "deep-nesting.json", "[" * 2000 + "]" * 2000)
    write("policy_json", "not-an-object.json", "[1, 2, 3]")


def remove_old_seeds():
    for loader in os.listdir(ROOT) if os.path.isdir(ROOT) else []:
        for name in os.listdir(os.path.join(ROOT, loader)):
            if name.startswith("seed-"):
                os.remove(os.path.join(ROOT, loader, name))


if __name__ == "__main__":
    remove_old_seeds()
    movingai()
    scen()
    yaml()
    images()
    tiled_json()
    tiled_tmx()
    tiled_data()
    ldtk()
    policy_json()
