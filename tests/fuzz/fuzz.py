# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The scene fuzzer (issue 21): random valid scenes, each run for a few
dozen steps of blockSettlingFoam.

    fuzz.py WORK [-n N] [-seed S] [-j J] [-steps K] [-keep]

Scene i is drawn from random.Random(S * 100003 + i), so one scene can be
repeated alone (-first i -n 1).  A scene is:
- 2D (two in three) or 3D; a closed box, 24-40 cells across in 2D, 12-16
  in 3D;
- blocks of symmetric shapes (2D: disc, plate of 2-5 elements, square,
  triangle, cross; 3D: sphere, rod of 2-4, square, cube of 8) with 0.5-8
  cells per element diameter (0.5-4 in 3D), density ratio 0.3-10, at
  random angles;
- a pile: blocks dropped one by one onto the bed, the walls and each other
  at random x (z), placed touching (or overlapping by 0.5 % of a radius,
  inside the allowed 1 %), some against a side wall; and a few free blocks
  above with random velocities; some fixed, some with a release time;
- LES (Smagorinsky) or laminar; one or two flow passes; serial or
  mpirun -np 2 (one scene in four);
- periodic along x (one scene in three, where the blocks are below a
  quarter of the box: cyclic patches instead of the side walls): the
  blocks placed against a side wall then straddle the periodic plane;
- a ridge for a bed (one scene in three: two slopes up to a random apex,
  a non-convex wall patch whose faces are the contact surface), the pile
  dropped onto it.

Each run must either end normally after its steps, with every block inside
the box (and above the ridge), finite fields (U, p_rgh of the last time; the block table) and
bounded velocities (blocks and mixture below |v0| + 3 g t + 0.5 m/s), or,
when the scene has an element narrower than one cell, stop before the first
step with a FatalIOError naming the block and "smaller than one cell".
Anything else is a failure: a crash, a refusal of a valid scene, an error
after the first step, a block outside.  Writes WORK/fuzz.md (one row per
scene) and ends with "N scenes: P passed (R of them refused as expected),
F failed", then "PASS" when F = 0.
"""
import math
import os
import random
import re
import shutil
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'regression', 'common'))
import sceneCase  # noqa: E402

G = 9.81


def shape_offsets(kind, n, s):
    """Element centres of a symmetric shape (centroid at 0), spacing s."""
    if kind in ('disc', 'sphere'):
        c = [(0, 0, 0)]
    elif kind in ('plate', 'rod'):
        c = [(i * s, 0, 0) for i in range(n)]
    elif kind == 'square':
        c = [(i * s, j * s, 0) for j in range(2) for i in range(2)]
    elif kind == 'triangle':
        c = [(0, 0, 0), (s, 0, 0), (0.5 * s, 0.5 * math.sqrt(3) * s, 0)]
    elif kind == 'cross':
        c = [(0, 0, 0), (s, 0, 0), (-s, 0, 0), (0, s, 0), (0, -s, 0)]
    elif kind == 'cube':
        c = [(i * s, j * s, k * s) for k in range(2) for j in range(2)
             for i in range(2)]
    else:
        raise ValueError(kind)
    c = np.array(c, dtype=float)
    return c - c.mean(axis=0)


def rotation(axis, deg):
    a = np.asarray(axis, dtype=float)
    a /= np.linalg.norm(a)
    t = math.radians(deg)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K


class Scene:
    """One random scene: its dictionaries and what to expect."""

    def __init__(self, index, seed, steps):
        rng = random.Random(seed * 100003 + index)
        self.index = index
        self.three_d = rng.random() < 1 / 3
        self.np = 2 if rng.random() < 0.25 else 1
        self.les = rng.random() < 0.5
        self.passes = rng.choice([1, 1, 2])
        td = self.three_d
        nx = rng.randint(12, 16) if td else rng.randint(24, 40)
        ny = int(nx * rng.uniform(1.0, 1.5))
        nz = nx if td else 1
        h = 0.05 / nx
        self.h = h
        self.cells = (nx, ny, nz)
        self.size = (nx * h, ny * h, nz * h)
        Lx, Ly, Lz = self.size

        # A few block kinds of the scene
        kinds = (['sphere', 'rod', 'square', 'cube'] if td else
                 ['disc', 'plate', 'square', 'triangle', 'cross'])
        self.cpd = rng.uniform(0.5, 4 if td else 8)
        r = 0.5 * self.cpd * h
        self.radius = r
        self.refuse = self.cpd < 1          # narrower than one cell
        shapes = {}
        offsets = {}
        for k in rng.sample(kinds, rng.randint(1, min(3, len(kinds)))):
            n = rng.randint(2, 4 if td else 5)
            s = r * rng.uniform(1.0, 2.0)
            off = shape_offsets(k, n, s)
            name = k
            shapes[name] = {'type': 'elements', 'elements': '(' + ' '.join(
                '(%.10g %.10g %.10g %.10g)' % (o[0], o[1], o[2], r)
                for o in off) + ')'}
            offsets[name] = off
        ratio = math.exp(rng.uniform(math.log(0.3), math.log(10)))
        self.ratio = ratio
        materials = {'m': {'density': 1000 * ratio, 'youngsModulus': 1e9,
                           'poissonRatio': 0.3, 'friction': 0.4,
                           'restitution': rng.choice([0.3, 0.7])}}

        # Periodic along x (its own generator, so that the other draws of a
        # seed stay those of before): where every block is below a quarter
        # of the box (world::check's bound, with the neighbour skin)
        reach = max(float(np.max(np.linalg.norm(o, axis=1))) + r
                    for o in offsets.values())
        self.periodic = (random.Random('periodic %d %d' % (seed, index)).random()
                         < 1 / 3 and 4 * reach + 0.4 * r < 0.95 * Lx)
        per = self.periodic

        def gap_x(dx):
            """dx, periodic: to the nearest image"""
            return (dx + 0.5 * Lx) % Lx - 0.5 * Lx if per else dx

        # A ridge for a bed (its own generator too): apex (xa, ha)
        prng = random.Random('ridge %d %d' % (seed, index))
        self.ridge = None
        if prng.random() < 1 / 3:
            self.ridge = (prng.uniform(0.3, 0.7) * Lx,
                          prng.uniform(0.05, 0.2) * Ly)
            xa, ha = self.ridge
            bx = np.linspace(0, Lx, 4001)
            by = np.where(bx < xa, ha * bx / xa, ha * (Lx - bx) / (Lx - xa))

        def bed_support(xe):
            """The lowest centre height of an element at x = xe clear of
            the bed (by 1e-3 r: the bed sampled at 4001 points)"""
            if self.ridge is None:
                return r
            dx = np.array([gap_x(d) for d in (xe - bx)]) if per else xe - bx
            near = np.abs(dx) < r
            return float(np.max(by[near] + np.sqrt(r * r - dx[near] ** 2))
                         ) + 1e-3 * r

        # The pile: drop blocks onto the bed and each other
        placed = []          # element centres and radii placed so far
        blocks = []
        tries = rng.randint(2, 12 if not td else 6)
        for _ in range(tries):
            name = rng.choice(list(shapes))
            if td:
                axis = [rng.uniform(-1, 1) for _ in range(3)]
                if np.linalg.norm(axis) < 0.1:
                    axis = [0, 0, 1]
                angle = rng.uniform(0, 360)
            else:
                axis, angle = [0, 0, 1], rng.uniform(0, 360)
            o = offsets[name] @ rotation(axis, angle).T
            lo = o.min(axis=0) - r
            hi = o.max(axis=0) + r
            # x (and z): at random, or against a side wall
            u = rng.random()
            if u < 0.2:
                X = -lo[0]
            elif u < 0.4:
                X = Lx - hi[0]
            else:
                X = rng.uniform(-lo[0], Lx - hi[0])
            if per and u < 0.4:
                # across the periodic plane instead of against the wall
                X = (X - 0.5 * (hi[0] - lo[0]) * (1 if u < 0.2 else -1)) % Lx
            Z = rng.uniform(-lo[2], Lz - hi[2]) if td else 0.5 * Lz
            if hi[0] - lo[0] > Lx or (td and hi[2] - lo[2] > Lz):
                continue
            # lowest Y: the bed, then every element below
            Y = max(bed_support((X + ok[0]) % Lx if per else X + ok[0])
                    - ok[1] for ok in o)
            for (c, rc) in placed:
                for ok in o:
                    dx = gap_x(X + ok[0] - c[0])
                    dz = (Z + ok[2] - c[2]) if td else 0.0
                    dh2 = dx * dx + dz * dz
                    if dh2 < (r + rc) ** 2:
                        Y = max(Y, c[1] + math.sqrt((r + rc) ** 2 - dh2)
                                - ok[1])
            Y -= rng.choice([0.0, 0.005 * r])
            if Y + hi[1] > 0.6 * Ly:
                continue
            x = np.array([X, Y, Z])
            for ok in o:
                placed.append((x + ok, r))
            b = {'shape': name, 'material': 'm',
                 'position': '(%.12g %.12g %.12g)' % (X, Y, Z),
                 'angle': angle}
            if td:
                b['axis'] = '(%.6g %.6g %.6g)' % tuple(axis)
            if rng.random() < 0.1:
                b['fixed'] = True
            blocks.append(b)
        # Free blocks above, with velocities
        self.v0 = 0.0
        for _ in range(rng.randint(0, 3)):
            name = rng.choice(list(shapes))
            angle = rng.uniform(0, 360)
            axis = [0, 0, 1]
            o = offsets[name] @ rotation(axis, angle).T
            lo = o.min(axis=0) - r
            hi = o.max(axis=0) + r
            if hi[0] - lo[0] > Lx or hi[1] - lo[1] > 0.35 * Ly:
                continue
            for attempt in range(50):
                X = rng.uniform(-lo[0], Lx - hi[0])
                Y = rng.uniform(0.62 * Ly - lo[1], Ly - hi[1])
                Z = rng.uniform(-lo[2], Lz - hi[2]) if td else 0.5 * Lz
                x = np.array([X, Y, Z])
                if all(math.hypot(gap_x(x[0] + ok[0] - c[0]),
                                  math.hypot(x[1] + ok[1] - c[1],
                                             x[2] + ok[2] - c[2]))
                       > r + rc + 1e-3 * r
                       for ok in o for (c, rc) in placed):
                    break
            else:
                continue
            for ok in o:
                placed.append((x + ok, r))
            b = {'shape': name, 'material': 'm',
                 'position': '(%.12g %.12g %.12g)' % (X, Y, Z),
                 'angle': angle}
            if rng.random() < 0.3:
                # held at rest until then
                b['releaseTime'] = 0.5 * steps * 1e-3
            else:
                v = [rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.02),
                     rng.uniform(-0.05, 0.05) if td else 0]
                self.v0 = max(self.v0, float(np.linalg.norm(v)))
                b['velocity'] = '(%.6g %.6g %.6g)' % tuple(v)
            blocks.append(b)
        self.n_blocks = len(blocks)
        self.refuse = self.refuse and self.n_blocks > 0
        self.shapes = shapes
        dem = {'contactModel': 'linearSpringDashpot',
               'youngsModulusScale': 1e-3, 'stepFraction': 0.02}
        self.block_properties = {'dem': dem, 'materials': materials,
                                 'shapes': shapes, 'blocks': blocks}
        self.coupling = {'maxBlockCourant': 0.25, 'maxVelocity': 20,
                         'nFlowPasses': self.passes}
        self.end_time = steps * 1e-3
        self.max_dt = 1e-3

    def describe(self):
        return ('%s %s%s%s%s, %dx%dx%d, %d blocks of %s, %.2g cells/diameter, '
                'ratio %.2g, %d pass%s' % (
                    '3D' if self.three_d else '2D',
                    'LES' if self.les else 'laminar',
                    ', np 2' if self.np > 1 else '',
                    ', periodic x' if self.periodic else '',
                    ', ridge bed' if self.ridge else '', *self.cells,
                    self.n_blocks, '+'.join(self.shapes), self.cpd,
                    self.ratio, self.passes, 'es' if self.passes > 1 else ''))


def last_blocks(case):
    """The block table's last time: array (nBlocks, columns) and names."""
    path = None
    for root, _, files in os.walk(os.path.join(case, 'postProcessing',
                                               'blocks')):
        if 'blockState.dat' in files:
            path = os.path.join(root, 'blockState.dat')
    if not path:
        return None, None
    names = None
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                names = line[1:].split()
            elif line.strip():
                rows.append(line.split())
    if not rows:
        return None, names
    t = rows[-1][0]
    last = [r for r in rows if r[0] == t]
    return np.array(last, dtype=float), names


def check(scene, o, case):
    """Problems of a run (empty: it passed)."""
    p = []
    if scene.refuse:
        if o.kind != 'io':
            p.append('expected a FatalIOError (an element narrower than a '
                     'cell), got %s, rc %d' % (o.kind, o.rc))
        elif 'smaller than one cell' not in o.message or \
                'block' not in o.message:
            p.append('the refusal does not name the block and the cell '
                     'size: ' + o.first_line()[:120])
        if o.steps:
            p.append('%d steps before the error' % o.steps)
        return p
    if o.kind or o.rc != 0:
        p.append('%s (rc %d) after %d steps: %s' % (
            'FatalIOError' if o.kind == 'io' else
            'FatalError' if o.kind else 'crash', o.rc, o.steps,
            o.first_line()[:160]))
        return p
    if 'End' not in o.log.split('\n')[-3:] and not re.search(r'^End\s*$',
                                                            o.log, re.M):
        p.append('no End in the log')
    tb, names = last_blocks(case)
    if tb is None:
        if scene.n_blocks:
            p.append('no block table')
        return p
    if not np.all(np.isfinite(tb)):
        p.append('non-finite numbers in the block table')
        return p
    col = {n: i for i, n in enumerate(names)}
    x = tb[:, [col['x'], col['y'], col['z']]]
    v = tb[:, [col['vx'], col['vy'], col['vz']]]
    L = np.array(scene.size)
    if np.any(x < -1e-12) or np.any(x > L + 1e-12):
        p.append('a block centre outside the box: %s' % x[np.any(
            (x < 0) | (x > L), axis=1)][0])
    if scene.ridge:
        xa, ha = scene.ridge
        bed = np.where(x[:, 0] < xa, ha * x[:, 0] / xa,
                       ha * (L[0] - x[:, 0]) / (L[0] - xa))
        if np.any(x[:, 1] < bed):
            p.append('a block centre below the ridge bed: %s'
                     % x[x[:, 1] < bed][0])
    t = scene.end_time
    bound = scene.v0 + 3 * G * t + 0.5
    vmax = float(np.max(np.linalg.norm(v, axis=1)))
    if vmax > bound:
        p.append('block speed %.3g m/s above %.3g' % (vmax, bound))
    umax = [float(m) for m in re.findall(r'^Mixture: max \|U\| = (\S+),',
                                         o.log, re.M)]
    if umax and max(umax) > bound:
        p.append('mixture speed %.3g m/s above %.3g' % (max(umax), bound))
    # finite fields at the last time
    times = [d for d in os.listdir(case) if re.match(r'^[0-9.eE+-]+$', d)]
    if scene.np > 1:
        times = [d for d in os.listdir(os.path.join(case, 'processor0'))
                 if re.match(r'^[0-9.eE+-]+$', d)]
    last = max(times, key=float)
    roots = [case] if scene.np == 1 else [os.path.join(case, d) for d in
                                          os.listdir(case)
                                          if d.startswith('processor')]
    for root in roots:
        for field in ('U', 'p_rgh'):
            text = open(os.path.join(root, last, field)).read()
            if re.search(r'\b(nan|inf)\b', text, re.I):
                p.append('non-finite %s at %s' % (field, last))
    if float(last) < t * (1 - 1e-6):
        p.append('ended at %s, not %g' % (last, t))
    return p


def run_scene(work, seed, steps, keep, i):
    s = Scene(i, seed, steps)
    case = os.path.join(work, 's%04d' % i)
    sceneCase.write_case(case, s.size, s.cells, s.block_properties,
                         s.coupling, three_d=s.three_d,
                         turbulence='LES' if s.les else 'laminar',
                         end_time=s.end_time, delta_t=s.max_dt / 10,
                         max_delta_t=s.max_dt, np=s.np, periodic=s.periodic,
                         ridge=s.ridge)
    sceneCase.mesh(case, s.np)
    o = sceneCase.run(case, np=s.np, timeout=900)
    problems = check(s, o, case)
    if not problems and not keep:
        shutil.rmtree(case, ignore_errors=True)
    return s, o, problems


def main(argv):
    work = os.path.abspath(argv[0])
    n, seed, jobs, steps, first, keep = 10, 1, 2, 30, 0, False
    i = 1
    while i < len(argv):
        a = argv[i]
        if a == '-n':
            n = int(argv[i + 1]); i += 1
        elif a == '-seed':
            seed = int(argv[i + 1]); i += 1
        elif a == '-j':
            jobs = int(argv[i + 1]); i += 1
        elif a == '-steps':
            steps = int(argv[i + 1]); i += 1
        elif a == '-first':
            first = int(argv[i + 1]); i += 1
        elif a == '-keep':
            keep = True
        else:
            print('fuzz.py: unknown option ' + a)
            return 2
        i += 1
    os.makedirs(work, exist_ok=True)
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        results = list(ex.map(lambda k: run_scene(work, seed, steps, keep, k),
                              range(first, first + n)))
    rows = ['| scene | what | steps | outcome |', '|---|---|---|---|']
    n_fail = n_ref = 0
    for s, o, problems in results:
        if problems:
            n_fail += 1
            outcome = 'FAIL: ' + '; '.join(problems)
            print('FAIL: scene %d (%s): %s' % (s.index, s.describe(),
                                               '; '.join(problems)))
        elif s.refuse:
            n_ref += 1
            outcome = 'refused: ' + o.first_line()[:100]
        else:
            outcome = 'passed'
        rows.append('| %d | %s | %d | %s |' % (s.index, s.describe(),
                                               o.steps, outcome))
    with open(os.path.join(work, 'fuzz.md'), 'w') as f:
        f.write('Seed %d, scenes %d-%d, %d steps of 1 ms at most\n\n'
                % (seed, first, first + n - 1, steps))
        f.write('\n'.join(rows) + '\n')
    print('%d scenes: %d passed (%d of them refused as expected), %d failed'
          % (n, n - n_fail, n_ref, n_fail))
    if n_fail:
        return 1
    print('PASS')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
