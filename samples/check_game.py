#!/usr/bin/env python3
"""Runs a sample game headless on the office and checks what it drew and logged (ctest):
samples/sdl_game (C++, SDL2) and samples/love (Lua, LÖVE, through the C plugin), which
share the scripted input of a --frames run.

Usage: check_game.py SCREENSHOT -- COMMAND...   (COMMAND writes SCREENSHOT)
- the log: at least one NPC reached its goal, no overlap by the game's own geometry;
- the screenshot, decoded here (PNG: zlib + the five row filters): NPC-coloured pixels
  away from every start (the NPCs moved), and path-coloured pixels (plans drawn).
"""
import os
import re
import struct
import subprocess
import sys
import zlib

NPC = (230, 80, 30)
PATH = (40, 110, 230)
STARTS = [(3.5, 3.5), (44.5, 24.5), (25.5, 45.5), (12.5, 30.5)]  # scriptedInput's, world units


def read_png(path):
    """Decodes a non-interlaced PNG of 8-bit RGB or RGBA, or of a palette (1 to 8 bits,
    as LÖVE's encoder writes when a frame has few colours), into rows of (r, g, b)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, palette = 8, b"", []
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body[:13])
            assert interlace == 0, "interlaced PNG"
            assert (colour in (2, 6) and depth == 8) or colour == 3, f"PNG colour type {colour}, depth {depth}"
        elif kind == b"PLTE":
            palette = [tuple(body[i:i + 3]) for i in range(0, len(body), 3)]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    bits = {2: 24, 6: 32, 3: depth}[colour]
    bpp = max(1, bits // 8)  # bytes to the left for the filters
    stride = (width * bits + 7) // 8
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        if colour == 3:
            per_byte = 8 // depth
            indices = [(line[x // per_byte] >> (8 - depth * (x % per_byte + 1))) & ((1 << depth) - 1)
                       for x in range(width)]
            rows.append([palette[i] for i in indices])
        else:
            channels = bits // 8
            rows.append([tuple(line[x * channels:x * channels + 3]) for x in range(width)])
        prev = line
    return width, height, rows


def main():
    split = sys.argv.index("--")
    shot, command = sys.argv[1], sys.argv[split + 1:]
    os.makedirs(os.path.dirname(os.path.abspath(shot)), exist_ok=True)
    if os.path.exists(shot):
        os.remove(shot)
    run = subprocess.run(command, capture_output=True, text=True, timeout=300)
    log = run.stdout + run.stderr
    assert run.returncode == 0, f"the game failed ({run.returncode}):\n{log}"
    summary = re.search(r"npcs (\d+), arrived (\d+), stuck (\d+), blocked moves (\d+), overlaps (\d+)", log)
    assert summary, f"no summary line:\n{log}"
    npcs, arrived, _, _, overlaps = map(int, summary.groups())
    assert arrived >= 1, f"no NPC reached its goal:\n{log}"
    assert overlaps == 0, f"{overlaps} NPC frames overlapped something:\n{log}"
    width, height, rows = read_png(shot)
    scale = width / 50.0  # the office is 50 x 50 world units
    npc_far, path = 0, 0
    for y, line in enumerate(rows):
        for x, rgb in enumerate(line):
            if rgb == PATH:
                path += 1
            if rgb == NPC:
                wx, wy = (x + 0.5) / scale, (height - y - 0.5) / scale
                if all((wx - sx) ** 2 + (wy - sy) ** 2 > 2.0 ** 2 for sx, sy in STARTS):
                    npc_far += 1
    assert npc_far > 0, "no NPC pixels away from the starts: the NPCs did not move"
    assert path > 0, "no path pixels: no plan was drawn"
    print(f"{os.path.basename(shot)}: {npcs} NPCs, {arrived} arrived, 0 overlaps; screenshot {width} x {height}: "
          f"{npc_far} NPC pixels away from the starts, {path} path pixels")


if __name__ == "__main__":
    main()
