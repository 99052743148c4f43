#!/usr/bin/env python3
"""Regenerate the locking corpus (test/data/locking/).

Every file here is made by this script: synthetic points from the generator
functions below (fixed seeds, Python's `random` module, '%.17g' output), or
random subsets of the PCL files test/data/bunny.pcd.xyz and lamppost.pcd.xyz
(lines copied verbatim). Run it from anywhere:

    python3 test/data/locking/make_corpus.py            # rewrite the corpus in place
    python3 test/data/locking/make_corpus.py --out DIR  # write it under DIR instead
    python3 test/data/locking/make_corpus.py --shared-subset FILE SEED FRACTION OUT.xyz
        # rebuild one line of shared_subsets.txt from the shared data directory
        # (FILE is a path, e.g. $PCL_GAMMA_SHARED_DATA_DIR/bunny.off.xyz)

Subsets (`subset` below, used for the PCL files and for shared_subsets.txt):
draw u = random.Random(seed).random() once per point, in file order, and keep
the point when u < fraction.
"""
import math
import os
import random
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TEST_DATA = os.path.dirname(HERE)


# ----------------------------------------------------------------- helpers

def unit_dir(r):
    """Uniform direction on the unit sphere (rejection from the cube)."""
    while True:
        x, y, z = r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)
        s = x*x + y*y + z*z
        if 1e-6 < s <= 1.0:
            s = math.sqrt(s)
            return x/s, y/s, z/s


def subset(pts, seed, frac):
    """Keep point i when the i-th draw of random.Random(seed).random() < frac."""
    r = random.Random(seed)
    return [p for p in pts if r.random() < frac]


def read_xyz(path):
    pts = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith('#'):
                continue
            a = line.split()
            pts.append((float(a[0]), float(a[1]), float(a[2])))
    return pts


def rotate(pts, seed):
    """Rotation z(a) x(b) z(c) with angles drawn from random.Random(seed)."""
    r = random.Random(seed)
    a, b, c = (r.uniform(0, 2*math.pi) for _ in range(3))

    def rz(p, t):
        return (math.cos(t)*p[0] - math.sin(t)*p[1], math.sin(t)*p[0] + math.cos(t)*p[1], p[2])

    def rx(p, t):
        return (p[0], math.cos(t)*p[1] - math.sin(t)*p[2], math.sin(t)*p[1] + math.cos(t)*p[2])
    return [rz(rx(rz(p, a), b), c) for p in pts]


# -------------------------------------------------------------- generators

def cube_volume(n, seed):
    """n points uniform in [0,1)^3 (fills the volume)."""
    r = random.Random(seed)
    return [(r.random(), r.random(), r.random()) for _ in range(n)]


def ball_volume(n, seed):
    """n points uniform in the unit ball (rejection from [-1,1]^3)."""
    r = random.Random(seed)
    pts = []
    while len(pts) < n:
        x, y, z = r.uniform(-1, 1), r.uniform(-1, 1), r.uniform(-1, 1)
        if x*x + y*y + z*z <= 1.0:
            pts.append((x, y, z))
    return pts


def torus_shell(n, seed, noise, R=1.0, a=0.4):
    """Area-uniform points on a torus (R, a); the tube radius of each point is
    a * (1 + gauss(0, noise)), i.e. noise is relative to the tube radius."""
    r = random.Random(seed)
    pts = []
    while len(pts) < n:
        u = r.uniform(0, 2*math.pi)
        v = r.uniform(0, 2*math.pi)
        if r.random() * (R + a) > R + a*math.cos(v):
            continue
        rr = a*(1 + r.gauss(0, noise))
        pts.append(((R + rr*math.cos(v))*math.cos(u), (R + rr*math.cos(v))*math.sin(u), rr*math.sin(v)))
    return pts


def bumpy(n, seed, amp=0.2, freq=5):
    """n points r = 1 + amp sin(freq theta) sin(freq phi) along uniform directions
    (like pcl_gamma_bench gen bumpy, but drawn with Python's random)."""
    r = random.Random(seed)
    pts = []
    for _ in range(n):
        x, y, z = unit_dir(r)
        th = math.acos(max(-1.0, min(1.0, z)))
        ph = math.atan2(y, x)
        rad = 1 + amp*math.sin(freq*th)*math.sin(freq*ph)
        pts.append((rad*x, rad*y, rad*z))
    return pts


def twospheres(n, seed, sep=1.8, neck=0.3):
    """Union of two unit spheres centred at (+-sep/2, 0, 0) (only the parts
    outside the other sphere) plus ~10 % of the points on a neck cylinder of
    radius `neck` along the x axis."""
    r = random.Random(seed)
    pts = []
    while len(pts) < n:
        if r.random() < 0.1:
            t = r.uniform(-sep/2, sep/2)
            a = r.uniform(0, 2*math.pi)
            pts.append((t, neck*math.cos(a), neck*math.sin(a)))
            continue
        x, y, z = unit_dir(r)
        c = sep/2 if r.random() < 0.5 else -sep/2
        px = x + c
        if (px + c)**2 + y*y + z*z < 1.0:
            continue
        pts.append((px, y, z))
    return pts


def bumpy_subset(n, seed, frac):
    """subset(bumpy(n, seed), seed + 1000, frac)."""
    return subset(bumpy(n, seed), seed + 1000, frac)


def twospheres_subset(n, seed, frac):
    """subset(twospheres(n, seed), seed + 1000, frac)."""
    return subset(twospheres(n, seed), seed + 1000, frac)


def clustered_torus(n, seed, nclusters=3, dense_frac=0.9, spread=0.1):
    """Points on the torus (R=1, a=0.4) surface: a fraction dense_frac in
    nclusters Gaussian clusters in (u, v) (sigma spread, 2*spread), the rest
    uniform in (u, v). Strongly non-uniform."""
    r = random.Random(seed)
    R, a = 1.0, 0.4
    cu = [(r.uniform(0, 2*math.pi), r.uniform(0, 2*math.pi)) for _ in range(nclusters)]
    pts = []
    for _ in range(n):
        if r.random() < dense_frac:
            c = cu[r.randrange(nclusters)]
            u, v = c[0] + r.gauss(0, spread), c[1] + r.gauss(0, 2*spread)
        else:
            u, v = r.uniform(0, 2*math.pi), r.uniform(0, 2*math.pi)
        pts.append(((R + a*math.cos(v))*math.cos(u), (R + a*math.cos(v))*math.sin(u), a*math.sin(v)))
    return pts


def bumpy_nonuniform(n, seed, dense_frac=0.8, cap=0.3):
    """The bumpy surface with dense_frac of the points in the cap theta <= cap
    (radians) around +z and the rest uniform over the surface; shuffled."""
    r = random.Random(seed)
    pts = []
    while len(pts) < n:
        x, y, z = unit_dir(r)
        th = math.acos(max(-1.0, min(1.0, z)))
        if len(pts) < dense_frac * n and th > cap:
            continue
        ph = math.atan2(y, x)
        rad = 1 + 0.2*math.sin(5*th)*math.sin(5*ph)
        pts.append((rad*x, rad*y, rad*z))
    r.shuffle(pts)
    return pts


def lattice(kind, k, seed=None, jitter=0.0):
    """k^3 cells of a 'sc', 'bcc' or 'fcc' lattice with unit spacing, each
    coordinate moved by uniform(-jitter, jitter); shuffled when seed is given."""
    r = random.Random(seed)
    base = {'sc': [(0, 0, 0)], 'bcc': [(0, 0, 0), (0.5, 0.5, 0.5)],
            'fcc': [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]}[kind]
    pts = []
    for i in range(k):
        for j in range(k):
            for l in range(k):
                for b in base:
                    p = [i + b[0], j + b[1], l + b[2]]
                    if jitter:
                        p = [v + r.uniform(-jitter, jitter) for v in p]
                    pts.append(tuple(float(v) for v in p))
    if seed is not None:
        r.shuffle(pts)
    return pts


def grid_rot(k, seed):
    """The integer grid k^3 (shuffled with seed), rotated by rotate(., seed + 1)."""
    return rotate(lattice('sc', k, seed), seed + 1)


def cube_faces_grid(k, seed=None, jitter=0.0):
    """The integer points of {0..k}^3 on the surface of the cube (a lattice on
    a surface), optionally jittered; shuffled when seed is given."""
    r = random.Random(seed)
    pts = []
    for i in range(k + 1):
        for j in range(k + 1):
            for l in range(k + 1):
                if 0 in (i, j, l) or k in (i, j, l):
                    if jitter:
                        pts.append((i + r.uniform(-jitter, jitter), j + r.uniform(-jitter, jitter),
                                    l + r.uniform(-jitter, jitter)))
                    else:
                        pts.append((float(i), float(j), float(l)))
    if seed is not None:
        r.shuffle(pts)
    return pts


def torus_grid(nu, nv, seed=None, jitter=0.0, R=1.0, a=0.4):
    """Parametric nu x nv (u, v) lattice on the torus (R, a); each parameter
    moved by uniform(-jitter, jitter) grid steps; shuffled when seed is given."""
    r = random.Random(seed)
    pts = []
    for i in range(nu):
        for j in range(nv):
            u, v = 2*math.pi*i/nu, 2*math.pi*j/nv
            if jitter:
                u += r.uniform(-jitter, jitter) * 2*math.pi/nu
                v += r.uniform(-jitter, jitter) * 2*math.pi/nv
            pts.append(((R + a*math.cos(v))*math.cos(u), (R + a*math.cos(v))*math.sin(u), a*math.sin(v)))
    if seed is not None:
        r.shuffle(pts)
    return pts


# ------------------------------------------------------------------ corpus

# (file, generator, arguments). Synthetic files are written with '%.17g'.
SYNTHETIC = [
    ('volume_cube_150.xyz', cube_volume, (150, 25)),
    ('volume_cube_500.xyz', cube_volume, (500, 1)),
    ('volume_ball_150.xyz', ball_volume, (150, 8)),
    ('shell_torus_noise10_300.xyz', torus_shell, (300, 22, 0.1)),
    ('shell_torus_noise1_300.xyz', torus_shell, (300, 48, 0.01)),
    ('subset_bumpy_60pct.xyz', bumpy_subset, (1000, 5, 0.6)),
    ('subset_twospheres_50pct.xyz', twospheres_subset, (1000, 32, 0.5)),
    ('nonuniform_clustered_torus_150.xyz', clustered_torus, (150, 39, 3, 0.9, 0.1)),
    ('nonuniform_clustered_torus_600.xyz', clustered_torus, (600, 102, 3, 0.9, 0.1)),
    ('nonuniform_bumpy_cap_500.xyz', bumpy_nonuniform, (500, 48)),
    ('lattice_fcc5_jitter1e-6.xyz', lattice, ('fcc', 5, 23, 1e-6)),
    ('lattice_grid9_rotated.xyz', grid_rot, (9, 0)),
    ('lattice_torus_grid_24x16_jitter.xyz', torus_grid, (24, 16, 6, 0.2)),
    # controls: same kinds, complete at c = 0
    ('controls/volume_cube_150.xyz', cube_volume, (150, 0)),
    ('controls/shell_torus_noise10_150.xyz', torus_shell, (150, 0, 0.1)),
    ('controls/subset_bumpy_30pct.xyz', bumpy_subset, (500, 0, 0.3)),
    ('controls/lattice_grid6.xyz', lattice, ('sc', 6, 1)),
    ('controls/lattice_cube_faces_6.xyz', cube_faces_grid, (6, 1)),
]

# (file, PCL file in test/data, seed, fraction): subset() of its lines, copied verbatim.
PCL_SUBSETS = [
    ('pcl_lamppost_subset_s29_20pct.xyz', 'lamppost.pcd.xyz', 29, 0.2),
    ('pcl_bunny_subset_s17_60pct.xyz', 'bunny.pcd.xyz', 17, 0.6),
]


def fmt(p):
    return '%.17g %.17g %.17g\n' % p


def line_subset(path, seed, frac):
    """subset() of the non-empty, non-comment lines of path, verbatim."""
    with open(path) as f:
        lines = [l for l in f if l.strip() and not l.lstrip().startswith('#')]
    return subset(lines, seed, frac)


def main(argv):
    if len(argv) == 5 and argv[0] == '--shared-subset':
        with open(argv[4], 'w') as f:
            f.writelines(line_subset(argv[1], int(argv[2]), float(argv[3])))
        return 0
    out = HERE
    if len(argv) == 2 and argv[0] == '--out':
        out = argv[1]
    elif argv:
        print(__doc__)
        return 1
    os.makedirs(os.path.join(out, 'controls'), exist_ok=True)
    for name, gen, args in SYNTHETIC:
        with open(os.path.join(out, name), 'w') as f:
            f.writelines(fmt(p) for p in gen(*args))
    for name, src, seed, frac in PCL_SUBSETS:
        with open(os.path.join(out, name), 'w') as f:
            f.writelines(line_subset(os.path.join(TEST_DATA, src), seed, frac))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
