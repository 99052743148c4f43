#!/usr/bin/env python3
"""Tables and a log-log plot from bench/run_speed.sh's JSON lines.

    bench/speed_report.py speed.jsonl speed.md speed.png

Medians over the runs of each tool and size. The plot is written with the
standard library only (zlib): wall-clock seconds against points, one line
per tool, in the colours listed in speed.md.
"""
import json
import math
import statistics
import struct
import sys
import zlib

COLOURS = {"afsr": (214, 39, 40), "pcl_gamma_1": (255, 127, 14)}
OTHER = (31, 119, 180)  # pcl_gamma with every thread


def median(xs):
    return statistics.median(xs) if xs else float("nan")


def load(path):
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if line:
                rows.append(json.loads(line))
    return rows


def tables(rows):
    out = []
    dl = [r for r in rows if r.get("delaunay")]
    if dl:
        out.append("| Delaunay, points | ours (s) | CGAL (s) | ratio | same cells | ours B/point | CGAL B/point |")
        out.append("|---|---|---|---|---|---|---|")
        cases = []
        for r in dl:
            if (r["case"], r["n"]) not in cases:
                cases.append((r["case"], r["n"]))
        for case, n in cases:
            got = {r.get("tool", "ratio"): r for r in dl if r["case"] == case and r["n"] == n}
            ours, cgal, ratio = got.get("pcl_gamma"), got.get("cgal"), got.get("ratio")
            if not ours or not cgal:
                continue
            out.append("| %s, %d | %.2f | %.2f | %.2f | %s | %.0f | %.0f |" % (
                case, n, ours["seconds"], cgal["seconds"], ours["seconds"] / cgal["seconds"],
                "yes" if ratio and ratio.get("cells_equal") else "no",
                ours["bytes_per_point"], cgal["bytes_per_point"]))
        out.append("")
    runs = [r for r in rows if "wall" in r]
    sizes = sorted({r["n"] for r in runs})
    tools = sorted({r["tool"] for r in runs}, key=lambda t: (t == "afsr", t))
    med = {}
    for t in tools:
        for n in sizes:
            sel = [r for r in runs if r["tool"] == t and r["n"] == n]
            if sel:
                med[t, n] = sel
    out.append("| points | tool | runs | wall (s) | / AFSR | peak (B/point) | load | Delaunay | constriction | augmentation |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        afsr = median([r["wall"] for r in med.get(("afsr", n), [])])
        for t in tools:
            sel = med.get((t, n))
            if not sel:
                continue
            wall = median([r["wall"] for r in sel])
            rss = median([r["peak_rss"] / n for r in sel])
            stage = ["", "", "", ""]
            if "stats" in sel[0]:
                for k, key in enumerate(["load", "delaunay", "constriction", "augmentation"]):
                    stage[k] = "%.2f" % median([r["stats"]["seconds"][key] for r in sel])
            ratio = "%.2f" % (wall / afsr) if not math.isnan(afsr) and t != "afsr" else ""
            out.append("| %d | %s | %d | %.2f | %s | %.0f | %s |" % (
                n, t, len(sel), wall, ratio, rss, " | ".join(stage)))
    out.append("")
    ours = [t for t in tools if t != "afsr"]
    for t in ours:
        for a, b in zip(sizes, sizes[1:]):
            if (t, a) in med and (t, b) in med:
                wa = median([r["wall"] for r in med[t, a]])
                wb = median([r["wall"] for r in med[t, b]])
                per10 = (wb / wa) ** (1.0 / math.log10(b / a))
                out.append("- %s: %d -> %d points, time x%.2f (x%.1f per 10x)" % (t, a, b, wb / wa, per10))
    out.append("")
    return "\n".join(out), med, sizes, tools


# A 3x5 font for the tick labels.
FONT = {
    "0": ["111", "101", "101", "101", "111"], "1": ["010", "110", "010", "010", "111"],
    "2": ["111", "001", "111", "100", "111"], "3": ["111", "001", "111", "001", "111"],
    "4": ["101", "101", "111", "001", "001"], "5": ["111", "100", "111", "001", "111"],
    "6": ["111", "100", "111", "101", "111"], "7": ["111", "001", "010", "010", "010"],
    "8": ["111", "101", "111", "101", "111"], "9": ["111", "101", "111", "001", "111"],
    "e": ["000", "111", "111", "100", "111"], ".": ["000", "000", "000", "000", "010"],
}


def plot(med, sizes, tools, path):
    w, h, left, right, top, bottom = 640, 420, 60, 20, 20, 40
    px = [[(255, 255, 255)] * w for _ in range(h)]

    def dot(x, y, c, r=1):
        for yy in range(int(y) - r, int(y) + r + 1):
            for xx in range(int(x) - r, int(x) + r + 1):
                if 0 <= xx < w and 0 <= yy < h:
                    px[yy][xx] = c

    def line(x0, y0, x1, y1, c, r=1):
        steps = int(max(abs(x1 - x0), abs(y1 - y0))) + 1
        for s in range(steps + 1):
            dot(x0 + (x1 - x0) * s / steps, y0 + (y1 - y0) * s / steps, c, r)

    def text(x, y, s, scale=2):
        for k, ch in enumerate(s):
            for row, bits in enumerate(FONT.get(ch, ["000"] * 5)):
                for col, b in enumerate(bits):
                    if b == "1":
                        for dy in range(scale):
                            for dx in range(scale):
                                px[y + row * scale + dy][x + (k * 4 + col) * scale + dx] = (0, 0, 0)

    walls = [median([r["wall"] for r in v]) for v in med.values()]
    if not walls or not sizes:
        return
    x_lo, x_hi = math.floor(math.log10(min(sizes))), math.ceil(math.log10(max(sizes)))
    y_lo, y_hi = math.floor(math.log10(min(walls))), math.ceil(math.log10(max(walls)))
    x_hi, y_hi = max(x_hi, x_lo + 1), max(y_hi, y_lo + 1)
    X = lambda n: left + (math.log10(n) - x_lo) / (x_hi - x_lo) * (w - left - right)
    Y = lambda s: h - bottom - (math.log10(s) - y_lo) / (y_hi - y_lo) * (h - top - bottom)
    grey = (200, 200, 200)
    for d in range(x_lo, x_hi + 1):
        line(X(10 ** d), top, X(10 ** d), h - bottom, grey, 0)
        text(int(X(10 ** d)) - 10, h - bottom + 8, "1e%d" % d)
    for d in range(y_lo, y_hi + 1):
        line(left, Y(10 ** d), w - right, Y(10 ** d), grey, 0)
        label = ("%g" % (10 ** d)) if d >= -1 else "1e%d" % d
        text(left - 8 - 8 * len(label), int(Y(10 ** d)) - 5, label)
    line(left, top, left, h - bottom, (0, 0, 0), 0)
    line(left, h - bottom, w - right, h - bottom, (0, 0, 0), 0)
    for t in tools:
        pts = [(X(n), Y(median([r["wall"] for r in med[t, n]]))) for n in sizes if (t, n) in med]
        c = COLOURS.get(t, OTHER)
        for a, b in zip(pts, pts[1:]):
            line(a[0], a[1], b[0], b[1], c, 1)
        for p in pts:
            dot(p[0], p[1], c, 3)
    raw = b"".join(b"\x00" + bytes(v for p in row for v in p) for row in px)
    chunk = lambda tag, data: struct.pack(">I", len(data)) + tag + data + struct.pack(
        ">I", zlib.crc32(tag + data) & 0xffffffff)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: speed_report.py speed.jsonl speed.md speed.png")
    rows = load(sys.argv[1])
    md, med, sizes, tools = tables(rows)
    legend = ", ".join("%s rgb%s" % (t, COLOURS.get(t, OTHER)) for t in tools)
    with open(sys.argv[2], "w") as f:
        f.write(md + "\nPlot colours: " + legend + "\n")
    plot(med, sizes, tools, sys.argv[3])
    print(md)


if __name__ == "__main__":
    main()
