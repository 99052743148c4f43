#!/usr/bin/env python3
"""Synthetic closed shapes with an exact truth, for the fidelity bench.

make_shapes.py SHAPE N SEED OUTDIR [--uneven]

Writes OUTDIR/SHAPE_N[_uneven].off (the truth: a fine triangulation of the
surface) and OUTDIR/SHAPE_N[_uneven].xyz (N points on that truth, 17 digits).
Points are area-uniform on the truth triangles, or with --uneven drawn with a
density that varies 20-fold across the shape (weight exp(3 z') for z' the
height scaled to [0, 1]).

SHAPE:
  candlestick  a surface of revolution: wide base, thin stem (radius 0.06 of
               the height), cup (the paper's fig. 5 kind)
  dumbbell     two spheres joined by a narrow neck
  bumpy        r = 1 + 0.2 sin(5 theta) sin(5 phi)
  plate        a thin plate: the superellipsoid |x|^8 + |y|^8 + |z/0.05|^8 = 1
  spiky        a star: r = 0.6 + 0.9 (sum over the six axis directions of
               exp(-(angle to it / 0.15)^2)), six thin arms
  twist        a square bar, |x|^5 + |y|^5 = 0.3^5 in section with rounded
               ends, height 2, twisted half a turn about z
  gear         a flat wheel of eight teeth: radius 1 + 0.15 cos(8 phi),
               height 0.5, superellipsoid ends
  dimpled      a sphere with three deep dents: r = 1 - 0.45 (sum over three
               directions of exp(-(angle to it / 0.35)^2))
(plate and spiky were added after the methods were tuned on the others, and
twist, gear and dimpled after the unfolding flips were: they are held out,
measured once.)
"""
import bisect
import math
import random
import sys


def stitch(rings, first, last, revolution_order):
    """The triangles of a closed surface: a fan from the pole `first` to the
    first ring, bands between consecutive rings, a fan from the last ring to
    `last`. revolution_order: the orientation and order of revolution()
    (rings from bottom to top); else that of the (theta, phi) grids."""
    tris = []
    n = len(rings[0])
    for j in range(n):
        k = (j + 1) % n
        if revolution_order:
            tris.append((first, rings[0][k], rings[0][j]))
            tris.append((last, rings[-1][j], rings[-1][k]))
        else:
            tris.append((first, rings[0][j], rings[0][k]))
            tris.append((last, rings[-1][k], rings[-1][j]))
    for a, b in zip(rings, rings[1:]):
        for j in range(n):
            k = (j + 1) % n
            if revolution_order:
                tris.append((a[j], a[k], b[k]))
                tris.append((a[j], b[k], b[j]))
            else:
                tris.append((a[j], b[j], b[k]))
                tris.append((a[j], b[k], a[k]))
    return tris


def revolution(profile, nz, nt):
    """A closed surface of revolution about z; profile(s) -> (r, z), s in [0, 1],
    r = 0 at both ends."""
    verts = []
    rings = []
    for i in range(1, nz):
        r, z = profile(i / nz)
        ring = []
        for j in range(nt):
            t = 2 * math.pi * j / nt
            ring.append(len(verts))
            verts.append((r * math.cos(t), r * math.sin(t), z))
        rings.append(ring)
    bottom = len(verts)
    verts.append((0.0, 0.0, profile(0.0)[1]))
    top = len(verts)
    verts.append((0.0, 0.0, profile(1.0)[1]))
    return verts, stitch(rings, bottom, top, True)


def smoothstep(a, b, x):
    t = min(max((x - a) / (b - a), 0.0), 1.0)
    return t * t * (3 - 2 * t)


def candlestick():
    # Profile by arc-ish parameter: base disc (r 0.5), stem (r 0.06), cup (r 0.35).
    def radius(z):
        base = 0.5 * (1 - smoothstep(0.08, 0.16, z))
        stem = 0.06
        cup = 0.35 * smoothstep(0.72, 0.86, z)
        return max(base, stem, cup)

    def profile(s):
        z = s
        r = radius(z)
        # Close the ends with a rounded cap.
        if s < 0.02:
            r *= math.sqrt(s / 0.02)
        if s > 0.98:
            r *= math.sqrt((1 - s) / 0.02)
        return r, z

    return revolution(profile, 600, 160)


def dumbbell():
    def profile(s):
        z = -1.2 + 2.4 * s
        a = max(0.0, 0.5 ** 2 - (z + 0.6) ** 2)
        b = max(0.0, 0.5 ** 2 - (z - 0.6) ** 2)
        r = max(math.sqrt(a), math.sqrt(b))
        neck = 0.12 if abs(z) < 0.25 else 0.0
        return max(r, neck * (1 - smoothstep(0.2, 0.25, abs(z))) + 0.0), z

    return revolution(profile, 600, 160)


def bumpy():
    verts = []
    nu, nv = 300, 600
    rings = []
    for i in range(1, nu):
        th = math.pi * i / nu
        ring = []
        for j in range(nv):
            ph = 2 * math.pi * j / nv
            r = 1 + 0.2 * math.sin(5 * th) * math.sin(5 * ph)
            ring.append(len(verts))
            verts.append((r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph),
                          r * math.cos(th)))
        rings.append(ring)
    top = len(verts)
    verts.append((0.0, 0.0, 1.0))
    bottom = len(verts)
    verts.append((0.0, 0.0, -1.0))
    return verts, stitch(rings, top, bottom, False)


def grid_surface(point, nu=300, nv=600):
    """A closed surface from point(theta, phi), theta in (0, pi) by rings and
    the two poles."""
    verts = []
    rings = []
    for i in range(1, nu):
        th = math.pi * i / nu
        ring = []
        for j in range(nv):
            ring.append(len(verts))
            verts.append(point(th, 2 * math.pi * j / nv))
        rings.append(ring)
    top = len(verts)
    verts.append(point(0.0, 0.0))
    bottom = len(verts)
    verts.append(point(math.pi, 0.0))
    return verts, stitch(rings, top, bottom, False)

def superquadric(e):
    """t -> sign(t) |t|^e: exponents below 1 make a superellipsoid boxy."""
    return lambda t: math.copysign(abs(t) ** e, t)


def plate():
    f = superquadric(0.25)

    def point(th, ph):
        eta = math.pi / 2 - th
        return (f(math.cos(eta)) * f(math.cos(ph)), f(math.cos(eta)) * f(math.sin(ph)),
                0.05 * f(math.sin(eta)))

    return grid_surface(point)


def spiky():
    axes = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]

    def point(th, ph):
        d = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
        r = 0.6
        for a in axes:
            c = max(-1.0, min(1.0, sum(x * y for x, y in zip(a, d))))
            r += 0.9 * math.exp(-(math.acos(c) / 0.15) ** 2)
        return (r * d[0], r * d[1], r * d[2])

    return grid_surface(point, 400, 800)


def twist():
    f = superquadric(0.4)

    def point(th, ph):
        x, y, z = 0.3 * f(math.sin(th)) * f(math.cos(ph)), 0.3 * f(math.sin(th)) * f(
            math.sin(ph)), f(math.cos(th))
        a = 0.5 * math.pi * z
        return (x * math.cos(a) - y * math.sin(a), x * math.sin(a) + y * math.cos(a), z)

    return grid_surface(point, 600, 300)


def gear():
    f = superquadric(0.3)

    def point(th, ph):
        r = 1 + 0.15 * math.cos(8 * ph)
        return (r * f(math.sin(th)) * math.cos(ph), r * f(math.sin(th)) * math.sin(ph),
                0.25 * f(math.cos(th)))

    return grid_surface(point, 300, 800)


def dimpled():
    dirs = [(1, 0, 0), (0, 1 / math.sqrt(2), 1 / math.sqrt(2)), (0, -0.6, -0.8)]

    def point(th, ph):
        d = (math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th))
        r = 1.0
        for a in dirs:
            c = max(-1.0, min(1.0, sum(x * y for x, y in zip(a, d))))
            r -= 0.45 * math.exp(-(math.acos(c) / 0.35) ** 2)
        return (r * d[0], r * d[1], r * d[2])

    return grid_surface(point)


def mushroom():
    # Held out for issue 11 (lines of sight): a stem under a wide cap, whose
    # underside is a deep annular overhang.
    outline = [(0.0, 0.0), (0.22, 0.0), (0.24, 0.04), (0.16, 0.12), (0.13, 0.45),
               (0.2, 0.52), (0.45, 0.55), (0.62, 0.58), (0.68, 0.66), (0.6, 0.8),
               (0.35, 0.93), (0.0, 0.97)]
    lengths = [math.dist(outline[i], outline[i + 1]) for i in range(len(outline) - 1)]
    total = sum(lengths)

    def profile(s):
        d = s * total
        for i, l in enumerate(lengths):
            if d <= l or i == len(lengths) - 1:
                t = min(d / l, 1.0)
                (r0, z0), (r1, z1) = outline[i], outline[i + 1]
                return r0 + t * (r1 - r0), z0 + t * (z1 - z0)
            d -= l

    return revolution(profile, 400, 160)


def area(p, q, r):
    u = [q[i] - p[i] for i in range(3)]
    v = [r[i] - p[i] for i in range(3)]
    w = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    return 0.5 * math.sqrt(sum(x * x for x in w))


def main():
    args = [a for a in sys.argv[1:] if not a.startswith('--')]
    uneven = '--uneven' in sys.argv
    if len(args) != 4:
        sys.exit(__doc__)
    shape, n, seed, outdir = args[0], int(float(args[1])), int(args[2]), args[3]
    verts, tris = {'candlestick': candlestick, 'dumbbell': dumbbell, 'bumpy': bumpy,
                   'plate': plate, 'spiky': spiky, 'twist': twist, 'gear': gear,
                   'dimpled': dimpled, 'mushroom': mushroom}[shape]()
    zs = [v[2] for v in verts]
    z0, z1 = min(zs), max(zs)
    weights = []
    for t in tris:
        p, q, r = (verts[i] for i in t)
        w = area(p, q, r)
        if uneven:
            zc = ((p[2] + q[2] + r[2]) / 3 - z0) / (z1 - z0)
            w *= math.exp(3 * zc)
        weights.append(w)
    cum = []
    s = 0.0
    for w in weights:
        s += w
        cum.append(s)
    rng = random.Random(seed)
    name = '%s/%s_%d%s' % (outdir, shape, n, '_uneven' if uneven else '')
    with open(name + '.xyz', 'w') as f:
        for _ in range(n):
            t = tris[min(bisect.bisect_left(cum, rng.random() * s), len(tris) - 1)]
            a, b = rng.random(), rng.random()
            if a + b > 1:
                a, b = 1 - a, 1 - b
            p, q, r = (verts[i] for i in t)
            x = [p[i] + a * (q[i] - p[i]) + b * (r[i] - p[i]) for i in range(3)]
            f.write('%r %r %r\n' % tuple(x))
    with open(name + '.off', 'w') as f:
        f.write('OFF\n%d %d 0\n' % (len(verts), len(tris)))
        for v in verts:
            f.write('%r %r %r\n' % v)
        for t in tris:
            f.write('3 %d %d %d\n' % t)
    print(name)


if __name__ == '__main__':
    main()
