#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus into corpus/ (run from anywhere).

Real files are copied from test/data; the rest are small synthetic point sets
in every encoding the readers take, and degenerate ones (a plane, a line,
duplicates, NaN, huge and tiny coordinates). The program's seeds start with
the format byte fuzz_program.cpp reads (0 xyz, 1 pcd, 2 ply, 3 obj).
"""
import math
import os
import shutil
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
OUT = os.path.join(HERE, "corpus")


def bumpy_sphere(n, offset=(0.0, 0.0, 0.0), scale=1.0):
    pts = []
    for i in range(n):
        z = 1.0 - (2.0 * i + 1.0) / n
        s = math.sqrt(1.0 - z * z)
        phi = 2.399963229728653 * i
        r = 1.0 + 0.15 * math.sin(3.0 * phi) * s
        pts.append((offset[0] + scale * r * s * math.cos(phi),
                    offset[1] + scale * r * s * math.sin(phi),
                    offset[2] + scale * r * z))
    return pts


def f32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


def xyz_text(pts):
    return "".join("%r %r %r\n" % p for p in pts).encode()


def obj_text(pts):
    body = "# seed\n" + "".join("v %r %r %r\n" % p for p in pts)
    return (body + "vn 0 0 1\nvt 0 0\nf 1 2 3\n").encode()


def lzf_literals(data):
    # Valid LZF made of literal runs only (a control byte below 32 copies
    # that many plus one bytes): enough for the reader to decompress.
    out = bytearray()
    for i in range(0, len(data), 32):
        chunk = data[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


def pcd(pts, kind, size=4, extra=False):
    fields = ["x", "y", "z"] + (["intensity"] if extra else [])
    sizes = [size] * 3 + ([4] if extra else [])
    types = "F " * len(fields)
    head = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            "FIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\nWIDTH %d\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" %
            (" ".join(fields), " ".join(map(str, sizes)), types.strip(),
             " ".join("1" for _ in fields), len(pts), len(pts), kind)).encode()
    fmt = "<d" if size == 8 else "<f"
    rows = [list(p) + ([1.5] if extra else []) for p in pts]
    if kind == "ascii":
        return head + "".join(" ".join("%r" % (v if size == 8 else f32(v)) for v in r) + "\n"
                              for r in rows).encode()
    if kind == "binary":
        return head + b"".join(struct.pack(fmt, v) for r in rows for v in r)
    soa = b"".join(struct.pack(fmt if c < 3 else "<f", r[c]) for c in range(len(fields))
                   for r in rows)
    packed = lzf_literals(soa)
    return head + struct.pack("<II", len(packed), len(soa)) + packed


def ply(pts, fmt, typ="double"):
    code = {"double": "d", "float": "f"}[typ]
    head = ("ply\nformat %s 1.0\ncomment seed\nelement camera 1\nproperty list uchar int ids\n"
            "element vertex %d\nproperty %s x\nproperty %s y\nproperty %s z\n"
            "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n" % (fmt, len(pts), typ, typ, typ)).encode()
    if fmt == "ascii":
        body = "2 7 8\n" + "".join("%r %r %r 200\n" % p for p in pts) + "3 0 1 2\n"
        return head + body.encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    body = struct.pack(e + "Bii", 2, 7, 8)
    for p in pts:
        body += struct.pack(e + code * 3 + "B", *p, 200)
    return head + body + struct.pack(e + "Biii", 3, 0, 1, 2)


def write(kind, name, data):
    os.makedirs(os.path.join(OUT, kind), exist_ok=True)
    with open(os.path.join(OUT, kind, name), "wb") as f:
        f.write(data)


def main():
    shutil.rmtree(OUT, ignore_errors=True)
    sphere = bumpy_sphere(60)
    sphere_f = [tuple(f32(v) for v in p) for p in sphere]
    utm = bumpy_sphere(60, (512351.03332, 4123462.47517, 104.74732))
    micro = bumpy_sphere(60, scale=1e-6)
    plane = [(float(i % 5), float(i // 5), 0.0) for i in range(25)]
    line = [(float(i), 2.0 * i, 3.0 * i) for i in range(10)]
    dups = sphere[:20] + sphere[:20]
    tetra = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
    huge = [(1e300 * x, 1e300 * y, 1e300 * z) for x, y, z in bumpy_sphere(20)] + [(1e308, 0.0, 0.0)]
    sets = {"sphere": sphere, "utm": utm, "micro": micro, "plane": plane, "line": line,
            "dups": dups, "tetra": tetra, "huge": huge}

    for name in ("bunny.pcd", "curve_close.pcd", "lamppost.pcd"):
        write("pcd", name.replace(".", "_"), open(os.path.join(DATA, name), "rb").read())
    write("xyz", "bunny", open(os.path.join(DATA, "bunny.pcd.xyz"), "rb").read())
    write("xyz", "planar", open(os.path.join(DATA, "planar.xyz"), "rb").read())
    write("xyz", "comments_nan", b"# x y z\n\n1 2 3\nnan 0 0\n4 5 6 7 8\n1e308 -4.9e-324 0\n")
    write("pcd", "header_only", pcd([], "ascii"))
    write("pcd", "nan", pcd([(math.nan,) * 3] * 4, "ascii"))
    # The header's last line without its newline (the reader once counted
    # the data from one byte past the end).
    write("pcd", "data_at_eof", pcd(sphere_f[:4], "binary").split(b"DATA binary\n")[0] + b"DATA binary")
    write("ply", "no_vertex", b"ply\nformat ascii 1.0\nelement face 0\nend_header\n")
    write("obj", "empty_v", b"v\nv 1 2\n")
    for name, pts in sets.items():
        write("xyz", name, xyz_text(pts))
        write("obj", name, obj_text(pts))
    for kind in ("ascii", "binary", "binary_compressed"):
        write("pcd", "sphere_f_" + kind, pcd(sphere_f, kind, 4, extra=True))
        write("pcd", "utm_d_" + kind, pcd(utm, kind, 8))
    for fmt in ("ascii", "binary_little_endian", "binary_big_endian"):
        write("ply", "sphere_d_" + fmt, ply(sphere, fmt))
        write("ply", "sphere_f_" + fmt, ply(sphere_f, fmt, "float"))

    # The whole program: one seed per format and set.
    for name, pts in sets.items():
        write("program", "xyz_" + name, b"\x00" + xyz_text(pts))
        write("program", "obj_" + name, b"\x03" + obj_text(pts))
    write("program", "pcd_utm_compressed", b"\x01" + pcd(utm, "binary_compressed", 8))
    write("program", "pcd_sphere_binary", b"\x01" + pcd(sphere_f, "binary", 4))
    write("program", "ply_sphere_le", b"\x02" + ply(sphere, "binary_little_endian"))
    write("program", "ply_micro_ascii", b"\x02" + ply(micro, "ascii"))


if __name__ == "__main__":
    main()
