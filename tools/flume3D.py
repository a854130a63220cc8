# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Images and deposit numbers of a 3D run of blocks dumped into a flume
section (tutorials/blockDumping3D): the bed is the plane y = 0, gravity along
-y, x along the flume, z across it.

Reads postProcessing/blocks/*/blockState.dat (every block's centre and
quaternion), postProcessing/blockShapes/ (blocks.dat: each block's shape;
<shape>.dat: its spheres about the centre of mass; blockBuilder::shapeReports)
and the raw planes of the `surfaces` function object `planes` (midPlane: the
flume's vertical mid-plane; nearBed: a plane just above the bed).

    python3 flume3D.py CASE [--out images] [--count 6] [--rest-speed 0.005]
                            [--box xmin xmax ymin ymax zmin zmax]

Writes into --out:
  snapshots.png   side views at --count written times: |U| on the mid-plane
                  and the units' spheres (all of them, projected on x-y)
  nearbed.png     |U| on the near-bed plane at the written time of the
                  largest near-bed speed, with the units' footprints
  mound.png       the deposit's height map over the bed at the end, its
                  profile along the flume (highest over z) and across it
and prints the deposit's numbers (also written as deposit3D.dat in CASE):
  ok              1 when every unit is at rest (speed below --rest-speed,
                  spin below --rest-speed / its bounding radius), no sphere
                  reaches through a wall of --box by more than 2 % of its
                  radius and no two units overlap by more than 2 % of the
                  smaller radius; else 0
  units, moving, outside, maxOverlap (/ radius), peakHeight [m], peakX,
  peakZ [m], footprint [m2] (bed area under the deposit), centreX, centreZ,
  spreadX, spreadZ [m] (mean and standard deviation of the units' centres)
"""
import argparse
import glob
import os
import sys

import numpy as np

import blockTables
import plotBlockSettling as pbs
import shapePicture


def shapes(case):
    """{block: (n x 4 offsets and radii)} from the shape reports"""
    folder = os.path.join(case, 'postProcessing', 'blockShapes')
    listing = os.path.join(folder, 'blocks.dat')
    if not os.path.isfile(listing):
        sys.exit('flume3D: no %s (run blockSettlingFoam first)' % listing)
    elements = {}
    cache = {}
    for line in open(listing):
        if line.startswith('#') or not line.strip():
            continue
        b, name = line.split()[:2]
        if name not in cache:
            cache[name] = shapePicture.readReport(os.path.join(folder, name + '.dat'))[1]
        elements[int(b)] = cache[name]
    return elements


class States(object):
    """Every block's pose at every time of blockState.dat"""

    def __init__(self, case, elements):
        self.elements = elements
        t = blockTables.blockState(case)
        a = t.array()
        col = {n: i for i, n in enumerate(t.names)}
        if 'qw' not in col:
            sys.exit('flume3D: %s is not a 3D run (no quaternion columns)' % case)
        self.a, self.col, self.names = a, col, list(t.names)
        self.times = np.unique(a[:, col['time']])

    def at(self, time):
        """{block: (centre, world offsets of its elements, velocity,
        omega)} at the table time nearest to time"""
        c = self.col
        tn = self.times[np.argmin(abs(self.times - time))]
        rows = self.a[self.a[:, c['time']] == tn]
        out = {}
        for r in rows:
            b = int(r[c['block']])
            out[b] = (
                r[[c['x'], c['y'], c['z']]],
                pbs.rotate(self.names, r, self.elements[b][:, :3]),
                r[[c['vx'], c['vy'], c['vz']]],
                r[[c['omega_x'], c['omega_y'], c['omega_z']]])
        return tn, out


def spheres(elements, poses):
    """(block ids, centres n x 3, radii n) of every sphere"""
    ids, cs, rs = [], [], []
    for b, (x, offsets, _, _) in poses.items():
        el = elements[b]
        cs.append(x + offsets)
        rs.append(el[:, 3])
        ids.append(np.full(len(el), b))
    return np.concatenate(ids), np.vstack(cs), np.concatenate(rs)


def readPlane(case, time, name):
    """(points n x 3, U n x 3) of a raw plane of the `planes` function
    object at the written time, or None"""
    for d in sorted(glob.glob(os.path.join(case, 'postProcessing', 'planes', '*'))):
        if blockTables.start_time(os.path.basename(d)) is None:
            continue
        if abs(float(os.path.basename(d)) - time) > 1e-9*max(1, abs(time)):
            continue
        for f in glob.glob(os.path.join(d, '*' + name + '*.raw')):
            a = np.loadtxt(f, comments='#')
            if a.ndim == 2 and a.shape[1] >= 6:
                return a[:, :3], a[:, 3:6]
    return None


def planeTimes(case):
    out = []
    for d in glob.glob(os.path.join(case, 'postProcessing', 'planes', '*')):
        t = blockTables.start_time(os.path.basename(d))
        if t is not None:
            out.append(t)
    return sorted(out)


def drawSpheres(ax, centres, radii, i, j, color='0.25'):
    from matplotlib.patches import Circle
    for c, r in zip(centres, radii):
        ax.add_patch(Circle((c[i], c[j]), r, facecolor=color, edgecolor='k',
                            linewidth=0.2, alpha=0.8))


def deposit(elements, poses, box, restSpeed):
    ids, c, r = spheres(elements, poses)
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    # A sphere outside: beyond a wall by more than 2 % of its radius (a
    # resting contact overlaps the wall a little)
    tol = 0.02*r[:, None]
    outside = int(np.sum(np.any(c - r[:, None] < lo - tol, axis=1)
                         | np.any(c + r[:, None] > hi + tol, axis=1)))
    # Largest overlap between spheres of different units, / smaller radius
    maxOverlap = 0.0
    for k in range(len(c)):
        d = np.linalg.norm(c[k + 1:] - c[k], axis=1)
        other = ids[k + 1:] != ids[k]
        ov = (r[k] + r[k + 1:] - d)/np.minimum(r[k], r[k + 1:])
        if np.any(other):
            maxOverlap = max(maxOverlap, float(np.max(np.where(other, ov, 0))))
    moving = 0
    for b, (x, _, v, w) in poses.items():
        reach = np.max(np.linalg.norm(elements[b][:, :3], axis=1) + elements[b][:, 3])
        if np.linalg.norm(v) > restSpeed or np.linalg.norm(w)*reach > restSpeed:
            moving += 1
    centres = np.array([p[0] for p in poses.values()])
    return ids, c, r, dict(
        units=len(poses), moving=moving, outside=outside,
        maxOverlap=maxOverlap,
        centreX=float(centres[:, 0].mean()), centreZ=float(centres[:, 2].mean()),
        spreadX=float(centres[:, 0].std()), spreadZ=float(centres[:, 2].std()))


def heightMap(c, r, box, n=200):
    """Top of the spheres over a grid of the bed: (x, z, h)"""
    x = np.linspace(box[0], box[1], n)
    z = np.linspace(box[4], box[5], max(2, int(n*(box[5] - box[4])/(box[1] - box[0]))))
    X, Z = np.meshgrid(x, z, indexing='ij')
    H = np.zeros_like(X)
    for ck, rk in zip(c, r):
        d2 = (X - ck[0])**2 + (Z - ck[2])**2
        inside = d2 < rk*rk
        H[inside] = np.maximum(H[inside], ck[1] + np.sqrt(rk*rk - d2[inside]))
    return x, z, H


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case')
    ap.add_argument('--out', default='images')
    ap.add_argument('--count', type=int, default=6)
    ap.add_argument('--rest-speed', type=float, default=0.005)
    ap.add_argument('--box', type=float, nargs=6,
                    default=[-0.15, 0.15, 0, 0.2, -0.05, 0.05])
    a = ap.parse_args()

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    case, box = a.case, a.box
    out = a.out if os.path.isabs(a.out) else os.path.join(case, a.out)
    os.makedirs(out, exist_ok=True)
    elements = shapes(case)
    states = States(case, elements)

    # Snapshots: side views at written times
    times = planeTimes(case)
    pick = [times[int(round(k))] for k in np.linspace(0, len(times) - 1, min(a.count, len(times)))] \
        if times else []
    if pick:
        cols = min(3, len(pick))
        rows = int(np.ceil(len(pick)/cols))
        fig, axes = plt.subplots(rows, cols, figsize=(4.2*cols, 3.2*rows), squeeze=False)
        vmax = 1e-12
        planes = [readPlane(case, t, 'midPlane') for t in pick]
        for p in planes:
            if p is not None:
                vmax = max(vmax, np.percentile(np.linalg.norm(p[1], axis=1), 99.5))
        for ax, t, p in zip(axes.flat, pick, planes):
            if p is not None:
                tc = ax.tricontourf(p[0][:, 0], p[0][:, 1], np.linalg.norm(p[1], axis=1),
                                    levels=np.linspace(0, vmax, 21), cmap='viridis', extend='max')
            tn, poses = states.at(t)
            _, c, r = spheres(elements, poses)
            drawSpheres(ax, c, r, 0, 1, color='0.85')
            ax.set_xlim(box[0], box[1])
            ax.set_ylim(box[2], box[3])
            ax.set_aspect('equal')
            ax.set_title('t = %.3g s' % t, fontsize=9)
            ax.tick_params(labelsize=7)
        for ax in list(axes.flat)[len(pick):]:
            ax.axis('off')
        if planes and planes[-1] is not None:
            fig.colorbar(tc, ax=list(axes.flat), shrink=0.8, label='|U| [m/s], mid-plane z = 0')
        fig.suptitle('blocks (all spheres, side view) and |U| on the mid-plane', fontsize=10)
        fig.savefig(os.path.join(out, 'snapshots.png'), dpi=110)
        plt.close(fig)

    # Near-bed speed at the written time of its largest value
    best, bestT = None, None
    for t in times:
        p = readPlane(case, t, 'nearBed')
        if p is None:
            continue
        s = np.linalg.norm(p[1][:, [0, 2]], axis=1).max()
        if best is None or s > best[0]:
            best, bestT = (s, p), t
    nearBedPeak = 0.0
    if best is not None:
        nearBedPeak = best[0]
        pts, U = best[1]
        fig, ax = plt.subplots(figsize=(7, 3))
        tc = ax.tricontourf(pts[:, 0], pts[:, 2], np.linalg.norm(U[:, [0, 2]], axis=1),
                            levels=21, cmap='magma')
        tn, poses = states.at(bestT)
        _, c, r = spheres(elements, poses)
        low = c[:, 1] - r < 0.02
        drawSpheres(ax, c[low], r[low], 0, 2, color='none')
        ax.set_aspect('equal')
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[4], box[5])
        ax.set_xlabel('x [m] (along the flume)')
        ax.set_ylabel('z [m]')
        fig.colorbar(tc, ax=ax, label='horizontal speed [m/s]')
        ax.set_title('near the bed (plane nearBed) at t = %.3g s; spheres within 2 cm of the bed'
                     % bestT, fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(out, 'nearbed.png'), dpi=110)
        plt.close(fig)

    # The deposit at the end
    tEnd, poses = states.at(states.times[-1])
    ids, c, r, numbers = deposit(elements, poses, box, a.rest_speed)
    x, z, H = heightMap(c, r, box)
    k = np.unravel_index(np.argmax(H), H.shape)
    dA = (x[1] - x[0])*(z[1] - z[0])
    numbers.update(peakHeight=float(H[k]), peakX=float(x[k[0]]), peakZ=float(z[k[1]]),
                   footprint=float(np.sum(H > 0)*dA), nearBedPeak=float(nearBedPeak),
                   time=float(tEnd))
    numbers['ok'] = int(numbers['moving'] == 0 and numbers['outside'] == 0
                        and numbers['maxOverlap'] <= 0.02)

    fig = plt.figure(figsize=(9, 6))
    ax0 = fig.add_subplot(2, 1, 1)
    im = ax0.imshow(H.T, origin='lower', extent=[x[0], x[-1], z[0], z[-1]],
                    cmap='terrain', vmin=0, vmax=max(H.max(), 1e-6))
    ax0.set_aspect('equal')
    ax0.set_xlabel('x [m]')
    ax0.set_ylabel('z [m]')
    fig.colorbar(im, ax=ax0, label='deposit height [m]')
    ax0.set_title('height map of the deposit at t = %.3g s (peak %.3g m at x = %.3g, z = %.3g)'
                  % (tEnd, H[k], x[k[0]], z[k[1]]), fontsize=9)
    ax1 = fig.add_subplot(2, 2, 3)
    ax1.plot(x, H.max(axis=1))
    ax1.set_xlabel('x [m]')
    ax1.set_ylabel('highest over z [m]')
    ax1.set_title('along the flume', fontsize=9)
    ax2 = fig.add_subplot(2, 2, 4)
    ax2.plot(z, H.max(axis=0))
    ax2.set_xlabel('z [m]')
    ax2.set_title('across the flume (highest over x)', fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'mound.png'), dpi=110)
    plt.close(fig)

    keys = ['ok', 'time', 'units', 'moving', 'outside', 'maxOverlap', 'peakHeight',
            'peakX', 'peakZ', 'footprint', 'centreX', 'centreZ', 'spreadX', 'spreadZ',
            'nearBedPeak']
    text = ''.join('%-12s %.6g\n' % (key, numbers[key]) for key in keys)
    with open(os.path.join(case, 'deposit3D.dat'), 'w') as f:
        f.write(text)
    sys.stdout.write(text)


if __name__ == '__main__':
    main()
