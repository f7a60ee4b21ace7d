"""Independent checks of `sgrl run` scene outputs (tests/cli/run_scenes.cmake).

Each check recomputes what the report claims from geometry, the exported grids, the
trajectory file or the decoded PNG, with code of its own (no sgrl code is reused).
Usage: run_scenes_check.py <check> <args...>; exit 0 when it holds, else an assertion.
"""
import collections
import csv
import json
import math
import struct
import sys
import zlib

TIMINGS = ("h_time_us", "astar_h_time_us", "astar_over_ssg_h_time", "mean_h_time_us", "mean_astar_h_time_us")


def read_grid(path):
    """sgrl export CSV (top row first) -> blocked[y][x] with row 0 at the bottom."""
    rows = [list(map(int, line)) for line in csv.reader(open(path))]
    return rows[::-1]


def free(grid, x, y):
    return 0 <= y < len(grid) and 0 <= x < len(grid[0]) and grid[y][x] == 0


def point_box_distance(p, centre, size):
    dx = max(0.0, abs(p[0] - centre[0]) - size[0] / 2)
    dy = max(0.0, abs(p[1] - centre[1]) - size[1] / 2)
    return math.hypot(dx, dy)


def inside_box(p, box, grow=0.0):
    return (abs(p[0] - box["centre"][0]) < box["size"][0] / 2 + grow and
            abs(p[1] - box["centre"][1]) < box["size"][1] / 2 + grow)


def side_passage_free(grid, box, a, b, width, others, side):
    """Samples the strip `width` wide beside the box (across a->b) on a 0.05 lattice."""
    length = math.hypot(b[0] - a[0], b[1] - a[1])
    d = ((b[0] - a[0]) / length, (b[1] - a[1]) / length)
    n = (-d[1] * side, d[0] * side)
    hw, hh = box["size"][0] / 2, box["size"][1] / 2
    half_along = abs(d[0]) * hw + abs(d[1]) * hh
    half_across = abs(n[0]) * hw + abs(n[1]) * hh
    steps_u, steps_v = int(2 * half_along / 0.05), int(width / 0.05)
    for i in range(steps_u + 1):
        u = -half_along + 1e-6 + (2 * half_along - 2e-6) * i / steps_u
        for j in range(steps_v + 1):
            v = half_across + 1e-6 + (width - 2e-6) * j / steps_v
            p = (box["centre"][0] + d[0] * u + n[0] * v, box["centre"][1] + d[1] * u + n[1] * v)
            if not free(grid, math.floor(p[0]), math.floor(p[1])):
                return False
            if any(inside_box(p, other) for other in others):
                return False
    return True


def check_obstacles(report_path, grid_path, most):
    report = json.load(open(report_path))
    grid = read_grid(grid_path)
    plan, boxes = report["plan"], report["obstacles"]
    assert report["obstacles_placed"] == len(boxes) <= int(most), (report["obstacles_placed"], len(boxes))
    start, goal = plan[0], plan[-1]
    for k, box in enumerate(boxes):
        i = box["segment"]
        a, b = plan[i], plan[i + 1]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        c = box["centre"]
        t = ((c[0] - a[0]) * (b[0] - a[0]) + (c[1] - a[1]) * (b[1] - a[1])) / length
        off = abs((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / length
        assert off < 1e-9 and 0 < t < length, ("box not on its plan segment", box, a, b)
        for end in (a, b, start, goal):
            assert point_box_distance(end, c, box["size"]) >= 1.5 - 1e-9, ("box too close to", end, box)
        assert point_box_distance(start, c, box["size"]) > 0.3, ("box on the agent", box)
        others = boxes[:k]  # the passage is checked against the boxes placed before it
        assert any(side_passage_free(grid, box, a, b, 1.2, others, s) for s in (1, -1)), ("no passage", box)
        for other in boxes[:k]:
            corners = [(c[0] + sx * box["size"][0] / 2, c[1] + sy * box["size"][1] / 2)
                       for sx in (-1, 1) for sy in (-1, 1)]
            apart = abs(c[0] - other["centre"][0]) >= (box["size"][0] + other["size"][0]) / 2 + 1.2 - 1e-9 or \
                abs(c[1] - other["centre"][1]) >= (box["size"][1] + other["size"][1]) / 2 + 1.2 - 1e-9
            assert apart, ("boxes closer than a passage", box, other, corners)


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if k not in TIMINGS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def check_same(first, second):
    a, b = json.loads(open(first).read()), json.loads(open(second).read())
    assert without_timings(a) == without_timings(b), "the same seed gave different reports"


def check_placements_differ(*paths):
    placements = {json.dumps([box["centre"] for box in json.load(open(p))["obstacles"]]) for p in paths}
    assert len(placements) > 1, ("every seed dropped the boxes in the same places", placements)


def components(grid):
    """Labels of 8-connected free cells, diagonal steps only past two free side cells."""
    label, count = {}, 0
    for y in range(len(grid)):
        for x in range(len(grid[0])):
            if grid[y][x] or (x, y) in label:
                continue
            count += 1
            label[(x, y)] = count
            queue = collections.deque([(x, y)])
            while queue:
                cx, cy = queue.popleft()
                for dx in (-1, 0, 1):
                    for dy in (-1, 0, 1):
                        nx, ny = cx + dx, cy + dy
                        if (dx or dy) and free(grid, nx, ny) and (nx, ny) not in label and \
                                (dx == 0 or dy == 0 or (free(grid, nx, cy) and free(grid, cx, ny))):
                            label[(nx, ny)] = count
                            queue.append((nx, ny))
    return label


def check_pairs(report_path, planning_path, count, min_length):
    report = json.load(open(report_path))
    planning = read_grid(planning_path)
    label = components(planning)
    sizes = collections.Counter(label.values())
    largest = max(sizes, key=lambda k: sizes[k])
    routes = report["routes"]
    assert len(routes) == int(count), len(routes)
    for r in routes:
        cells = []
        for p in (r["from"], r["to"]):
            cell = (math.floor(p[0]), math.floor(p[1]))
            assert p == [cell[0] + 0.5, cell[1] + 0.5], ("not a cell centre", p)
            assert label.get(cell) == largest, ("not on the largest connected region", p)
            cells.append(cell)
        assert math.dist(r["from"], r["to"]) >= float(min_length), ("route too short", r["from"], r["to"])
        assert r["ssg_path_length"] > 0 and abs(r["ssg_path_length"] - r["astar_path_length"]) < 1e-9, r
    s = report["summary"]
    arrived = [r for r in routes if r["arrived"]]
    assert s["routes"] == len(routes) and s["arrived"] == len(arrived), s
    assert abs(s["mean_action_switching_frequency"] -
               sum(r["action_switching_frequency"] for r in routes) / len(routes)) < 1e-12, s
    assert all(0.0 <= r["oa_share"] <= 1.0 for r in routes), [r["oa_share"] for r in routes]
    assert abs(s["mean_oa_share"] - sum(r["oa_share"] for r in routes) / len(routes)) < 1e-12, s
    if arrived:
        assert abs(s["mean_length_ratio"] - sum(r["length_ratio"] for r in arrived) / len(arrived)) < 1e-12, s
    assert abs(s["mean_h_time_us"] - sum(r["h_time_us"] for r in routes) / len(routes)) < 1e-9, s


def read_png(path):
    """8-bit RGBA, non-interlaced PNG -> (width, height, rows of (r, g, b, a))."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and colour == 6 and interlace == 0, (depth, colour, interlace)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, previous = zlib.decompress(idat), width * 4, [], bytearray(width * 4)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            left = line[i - 4] if i >= 4 else 0
            up, up_left = previous[i], previous[i - 4] if i >= 4 else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - up_left
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - up_left)
                line[i] = (line[i] + (left if pa <= pb and pa <= pc else up if pb <= pc else up_left)) & 255
        rows.append([tuple(line[i:i + 4]) for i in range(0, stride, 4)])
        previous = line
    return width, height, rows


def check_png(png_path, report_path, trajectory_path, planning_path, map_cells):
    width, height, rows = read_png(png_path)
    cells = int(map_cells)
    assert width == height and width % cells == 0 and 800 <= width <= 1600, (width, height)
    scale = width / cells  # pixels per world unit (the office's cells are 1 unit)
    blue = sum(row.count((30, 90, 230, 255)) for row in rows)
    assert blue > 100, ("too few blue (SSG path) pixels", blue)
    planning = read_grid(planning_path)
    poses = [tuple(map(float, r)) for r in list(csv.reader(open(trajectory_path)))[1:]]
    checked = black = 0
    for _, x, y, _ in poses[5:-5:7]:
        if not free(planning, math.floor(x), math.floor(y)):
            continue
        checked += 1
        px, py = int(x * scale), int((cells - y) * scale)
        near = [rows[j][i] for j in range(py - 1, py + 2) for i in range(px - 1, px + 2)]
        black += any(p[:3] == (0, 0, 0) for p in near)
    assert checked > 10 and black >= 0.9 * checked, ("trajectory not drawn black", black, checked)
    report = json.load(open(report_path))
    for box in report["obstacles"]:
        c, h = box["centre"], (box["size"][0] / 4, box["size"][1] / 4)
        spots = [(c[0] + sx * h[0], c[1] + sy * h[1]) for sx in (-1, 1) for sy in (-1, 1)]
        grey = [rows[int((cells - y) * scale)][int(x * scale)][:3] == (120, 120, 120) for x, y in spots]
        assert any(grey), ("box not drawn grey", box)


def check_view_round_box(report_path):
    """Prints the rectangle 12 x 8 round the report's first box, for --png-view."""
    c = json.load(open(report_path))["obstacles"][0]["centre"]
    print(f"{c[0] - 6!r},{c[1] - 4!r},{c[0] + 6!r},{c[1] + 4!r}")


def check_png_view(png_path, report_path, view_text):
    """--png-view: the rectangle at 1400 px on its long side, the first box grey at its place."""
    width, height, rows = read_png(png_path)
    x0, y0, x1, y1 = map(float, view_text.split(","))
    scale = 1400 / max(x1 - x0, y1 - y0)
    assert (width, height) == (math.ceil((x1 - x0) * scale), math.ceil((y1 - y0) * scale)), (width, height)
    box = json.load(open(report_path))["obstacles"][0]
    c, h = box["centre"], (box["size"][0] / 4, box["size"][1] / 4)
    spots = [(c[0] + sx * h[0], c[1] + sy * h[1]) for sx in (-1, 1) for sy in (-1, 1)]
    grey = [rows[int((y1 - y) * scale)][int((x - x0) * scale)][:3] == (120, 120, 120) for x, y in spots]
    assert sum(grey) >= 2, ("box not drawn grey in the view", box, grey)


def check_crowd(report_path, trajectory_path, agents):
    report = json.load(open(report_path))
    n = int(agents)
    assert report["agents"] == n and len(report["per_agent"]) == n, report["agents"]
    by_time = collections.defaultdict(dict)
    for agent, t, x, y, _ in (tuple(r) for r in list(csv.reader(open(trajectory_path)))[1:]):
        by_time[t][int(agent)] = (float(x), float(y))
    assert len(by_time["0.0"]) == n
    last = max(by_time, key=float)
    for i, a in enumerate(report["per_agent"]):
        assert math.dist(a["from"], a["to"]) > 0, a
        assert math.dist(a["end"], by_time[last][i]) < 1e-9, ("end is not the last pose", a, by_time[last][i])
    for t, where in by_time.items():
        points = list(where.values())
        for i in range(len(points)):
            for j in range(i):
                assert math.dist(points[i], points[j]) >= 0.6 - 1e-9, ("agents overlap at", t, points[i], points[j])
    assert report["arrived"] == sum(a["status"] == "arrived" for a in report["per_agent"]), report["arrived"]
    assert report["collisions"] == sum(a["collisions"] for a in report["per_agent"])
    assert 0 < report["step_ms_mean"] <= report["step_ms_max"], report


if __name__ == "__main__":
    globals()["check_" + sys.argv[1]](*sys.argv[2:])
