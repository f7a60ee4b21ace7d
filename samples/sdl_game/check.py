#!/usr/bin/env python3
"""Runs the SDL2 game headless on a level and checks what it drew and logged (ctest).

Usage: check.py GAME LEVEL WORK_DIR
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
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 6, "expected 8-bit RGBA"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 4
    rows, prev = [], bytearray(stride)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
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
        rows.append(line)
        prev = line
    return width, height, rows


def main():
    game, level, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    shot = os.path.join(work, "sdl_game.png")
    run = subprocess.run([game, level, "--frames", "900", "--screenshot", shot], capture_output=True, text=True,
                         timeout=300)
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
        for x in range(width):
            rgb = tuple(line[x * 4:x * 4 + 3])
            if rgb == PATH:
                path += 1
            if rgb == NPC:
                wx, wy = (x + 0.5) / scale, (height - y - 0.5) / scale
                if all((wx - sx) ** 2 + (wy - sy) ** 2 > 2.0 ** 2 for sx, sy in STARTS):
                    npc_far += 1
    assert npc_far > 0, "no NPC pixels away from the starts: the NPCs did not move"
    assert path > 0, "no path pixels: no plan was drawn"
    print(f"sdl_game: {npcs} NPCs, {arrived} arrived, 0 overlaps; screenshot {width} x {height}: "
          f"{npc_far} NPC pixels away from the starts, {path} path pixels")


if __name__ == "__main__":
    main()
