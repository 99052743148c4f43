#!/usr/bin/env python3
# pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
# SPDX-License-Identifier: BSD-3-Clause
#
# render_ply.py MESH.ply OUT.png [YAW]
#
# A dependency-free look at a PLY triangle mesh, ASCII or binary little-endian
# (as pcl_gamma_reconstruct writes it): orthographic view, z-buffer, flat
# shading. Faces whose outward normal points away from the viewer but are
# still visible are drawn red, so
# a wrongly oriented or non-closed mesh shows at a glance. Pure Python: slow
# beyond ~20k triangles, meant for a quick check, not for figures.
import math
import struct
import sys
import zlib

if len(sys.argv) < 3:
    sys.exit('usage: render_ply.py MESH.ply OUT.png [YAW]')
path, out = sys.argv[1], sys.argv[2]
data = open(path, 'rb').read()
end = data.index(b'end_header') + len(b'end_header')
end = data.index(b'\n', end) + 1
fmt, nv, nf, props, elem = 'ascii', 0, 0, [], None
for line in data[:end].decode('ascii', 'replace').splitlines():
    t = line.split()
    if t[:1] == ['format']: fmt = t[1]
    if t[:1] == ['element']:
        elem = t[1]
        if elem == 'vertex': nv = int(t[2])
        if elem == 'face': nf = int(t[2])
    if t[:1] == ['property'] and elem == 'vertex': props.append(t[1])
if fmt == 'ascii':
    lines = data[end:].decode('ascii').split('\n')
    V = [tuple(map(float, lines[k].split()[:3])) for k in range(nv)]
    F = [tuple(map(int, lines[nv + k].split()[1:4])) for k in range(nf)]
elif fmt == 'binary_little_endian':
    # The program writes x y z (float or double) and faces as uchar 3 + 3 ints.
    codes = {'float': 'f', 'float32': 'f', 'double': 'd', 'float64': 'd', 'uchar': 'B',
             'uint8': 'B', 'int': 'i', 'int32': 'i'}
    vfmt = '<' + ''.join(codes[p] for p in props)
    vsize = struct.calcsize(vfmt)
    V = [struct.unpack_from(vfmt, data, end + k * vsize)[:3] for k in range(nv)]
    base = end + nv * vsize
    F = [struct.unpack_from('<Biii', data, base + k * 13)[1:] for k in range(nf)]
else:
    sys.exit('render_ply.py: unsupported PLY format ' + fmt)
cx = [sum(v[j] for v in V) / nv for j in range(3)]
V = [tuple(v[j] - cx[j] for j in range(3)) for v in V]
ext = max(max(abs(c) for c in v) for v in V)
ay, ax = float(sys.argv[3]) if len(sys.argv) > 3 else 0.6, 0.3
def rot(p):
    x, y, z = p
    x, z = x * math.cos(ay) + z * math.sin(ay), -x * math.sin(ay) + z * math.cos(ay)
    y, z = y * math.cos(ax) - z * math.sin(ax), y * math.sin(ax) + z * math.cos(ax)
    return x, y, z
R = [rot(v) for v in V]
W = H = 500
zb = [[-1e30] * W for _ in range(H)]; img = [[(255, 255, 255)] * W for _ in range(H)]
def scr(p): return ((p[0] / ext * 0.45 + 0.5) * W, (0.5 - p[1] / ext * 0.45) * H, p[2])
for f in F:
    a, b, c = R[f[0]], R[f[1]], R[f[2]]
    u = [b[k] - a[k] for k in range(3)]; v = [c[k] - a[k] for k in range(3)]
    n = [u[1]*v[2]-u[2]*v[1], u[2]*v[0]-u[0]*v[2], u[0]*v[1]-u[1]*v[0]]
    ln = math.sqrt(sum(x*x for x in n)) or 1
    facing = n[2] / ln  # towards the viewer (+z)
    col = (int(60 + 190 * facing),) * 3 if facing > 0 else (int(120 - 100 * facing), 30, 30)
    P = [scr(a), scr(b), scr(c)]
    xs = [p[0] for p in P]; ys = [p[1] for p in P]
    x0, x1 = max(0, int(min(xs))), min(W - 1, int(max(xs)) + 1)
    y0, y1 = max(0, int(min(ys))), min(H - 1, int(max(ys)) + 1)
    (Ax, Ay, Az), (Bx, By, Bz), (Cx, Cy, Cz) = P
    den = (By - Cy) * (Ax - Cx) + (Cx - Bx) * (Ay - Cy)
    if abs(den) < 1e-12: continue
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            l1 = ((By - Cy) * (x - Cx) + (Cx - Bx) * (y - Cy)) / den
            l2 = ((Cy - Ay) * (x - Cx) + (Ax - Cx) * (y - Cy)) / den
            l3 = 1 - l1 - l2
            if l1 < 0 or l2 < 0 or l3 < 0: continue
            z = l1 * Az + l2 * Bz + l3 * Cz
            if z > zb[y][x]: zb[y][x] = z; img[y][x] = col
raw = b''.join(b'\x00' + bytes([c for px in row for c in px]) for row in img)
def chunk(t, d): return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
png = b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 8, 2, 0, 0, 0)) + chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b'')
open(out, 'wb').write(png)
print('%s: %d vertices, %d triangles -> %s' % (path, nv, nf, out))
