#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Snapshot sequence of a 2D blockSettling run: the blocks' elements drawn
over a cell field (the paper's Fig. 6: blocks with P_kSGS).

Usage:
    snapshots.py <case> [--field PkSGS] [--count 6] [--times T1,T2,...]
                 [--linear] --out DIR
    snapshots.py <case> --peak-near-bed
        prints the name of the written time at which the near-bed speed
        (etc/caseDicts/nearBedVelocity samples) is largest

Needs ASCII fields and the cell centres C of any one time (postProcess
-func writeCellCentres -latestTime). The blocks are drawn from blockSystem's
table (postProcessing/blocks/*/blockState.dat: centre, angle or quaternion)
with the elements the blockKinematics header lists in each block's own
frame: at each snapshot time the row nearest in time is drawn. Colours:
log10 of the field (--linear: the field itself), clipped to 4 decades below
its maximum over the snapshots. Writes DIR/snapshots.png (one panel per time) and
DIR/snapshot_<time>.png.
"""
import argparse
import glob
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt                         # noqa: E402
from matplotlib.collections import PatchCollection      # noqa: E402
from matplotlib.patches import Circle                   # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blockTables                                      # noqa: E402
import plotBlockSettling as pbs                         # noqa: E402


def read_internal_field(path):
    """Values of an ASCII OpenFOAM volField's internalField (scalars, or
    vectors as an (n, 3) array); a uniform field comes back as one value."""
    with open(path) as f:
        text = f.read()
    i = text.index('internalField')
    head = text[i:i + 200].split(None, 2)
    if head[1] == 'uniform':
        value = head[2].split(';')[0].strip().strip('()')
        return np.array([float(v) for v in value.split()])
    # nonuniform List<type> N ( ... )
    j = text.index('(', i)
    k = text.index(';', j)
    body = text[j + 1:text.rindex(')', j, k)]
    values = np.array(body.replace('(', ' ').replace(')', ' ').split(),
                      dtype=float)
    if 'List<vector>' in text[i:j]:
        values = values.reshape(-1, 3)
    return values


def written_times(case):
    return sorted((d for d in os.listdir(case)
                   if pbs._float(d) is not None and float(d) > 0
                   and os.path.isdir(os.path.join(case, d))), key=float)


def all_blocks(case):
    """(names, rows, {block: element array (n, 4)}): the rows of
    blockSystem's table (blockState.dat) of the blocks whose elements the
    blockKinematics header lists, and those elements."""
    try:
        elements = blockTables.elements(blockTables.blockKinematics(case))
        state = blockTables.blockState(case)
    except blockTables.MissingData as e:
        raise pbs.MissingData(str(e))
    rows = state.array()
    rows = rows[np.isin(rows[:, state.index('block')], list(elements))]
    return state.names, rows, elements


def circles_at(names, rows, elements, t):
    """Element circles (x, y, r) of every block at the row nearest t."""
    out = []
    bcol = pbs.column(names, rows, 'block')
    for b, el in elements.items():
        sel = rows[bcol == b]
        if not len(sel):
            continue
        row = sel[np.argmin(np.abs(sel[:, names.index('time')] - t))]
        centre = np.array([row[names.index(k)] for k in 'xyz'])
        world = centre + pbs.rotate(names, row, el[:, :3])
        out.extend((p[0], p[1], r) for p, r in zip(world, el[:, 3]))
    return out


def peak_near_bed(case):
    best, bestTime = -1.0, None
    for t in written_times(case):
        for p in glob.glob(os.path.join(case, 'postProcessing', '*', t,
                                        '*_U.xy')):
            d = blockTables.rawSet(p, 'U')
            speed = np.hypot(d['U_x'], d['U_y']).max()
            if speed > best:
                best, bestTime = speed, t
    if bestTime is None:
        raise SystemExit('snapshots: no near-bed samples in ' + case)
    return bestTime


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('case')
    p.add_argument('--field', default='PkSGS')
    p.add_argument('--count', type=int, default=6)
    p.add_argument('--times', default=None)
    p.add_argument('--linear', action='store_true')
    p.add_argument('--out', default=None)
    p.add_argument('--peak-near-bed', action='store_true')
    args = p.parse_args(argv)
    case = args.case

    if args.peak_near_bed:
        print(peak_near_bed(case))
        return 0
    if not args.out:
        raise SystemExit('snapshots: --out DIR is needed')

    times = written_times(case)
    if args.times:
        times = [t for t in args.times.split(',') if t in times]
    elif len(times) > args.count:
        pick = np.linspace(0, len(times) - 1, args.count).round().astype(int)
        times = [times[i] for i in sorted(set(pick))]
    if not times:
        raise SystemExit('snapshots: no written times in ' + case)

    cpaths = sorted(glob.glob(os.path.join(case, '*', 'C')))
    if not cpaths:
        raise SystemExit('snapshots: no cell centres C (run postProcess '
                         '-func writeCellCentres -latestTime)')
    C = read_internal_field(cpaths[-1])
    names, rows, elements = all_blocks(case)
    L, U, T, dimless = pbs.scales(case, argparse.Namespace(L=None, U=None))

    fields = {}
    for t in times:
        path = os.path.join(case, t, args.field)
        if not os.path.exists(path):
            raise SystemExit('snapshots: no field %s at time %s'
                             % (args.field, t))
        f = read_internal_field(path)
        fields[t] = np.full(len(C), f[0]) if f.size == 1 else f
    vmax = max(np.max(f) for f in fields.values())
    if args.linear or vmax <= 0:
        vmin, norm = 0.0, None
    else:
        vmin = vmax*1e-4
        norm = matplotlib.colors.LogNorm(vmin=vmin, vmax=vmax)

    os.makedirs(args.out, exist_ok=True)
    xlo, xhi = C[:, 0].min(), C[:, 0].max()
    ylo, yhi = C[:, 1].min(), C[:, 1].max()
    aspect = (yhi - ylo)/max(xhi - xlo, 1e-30)
    ncol = min(3, len(times))
    nrow = int(np.ceil(len(times)/ncol))
    big, axes = plt.subplots(nrow, ncol, figsize=(4.2*ncol,
                                                  4.2*nrow*aspect + 0.6),
                             squeeze=False)
    for k, t in enumerate(times):
        val = np.clip(fields[t], vmin if norm else None, None)
        panels = [axes.flat[k]]
        single, sax = plt.subplots(figsize=(6, 6*aspect + 0.8))
        panels.append(sax)
        for ax in panels:
            im = ax.tripcolor(C[:, 0]/L, C[:, 1]/L, val, shading='gouraud',
                              cmap='viridis', norm=norm,
                              vmin=None if norm else vmin,
                              vmax=None if norm else vmax)
            circ = [Circle((x/L, y/L), r/L) for x, y, r in
                    circles_at(names, rows, elements, float(t))]
            ax.add_collection(PatchCollection(circ, facecolor='0.85',
                                              edgecolor='k', linewidth=0.3))
            ax.set_aspect('equal')
            ax.set_xlim(xlo/L, xhi/L)
            ax.set_ylim(ylo/L, yhi/L)
            ax.set_title('t/T = %.3g' % (float(t)/T) if dimless
                         else 't = %s s' % t, fontsize=9)
            ax.set_xlabel('x/L' if dimless else 'x [m]')
            ax.set_ylabel('y/L' if dimless else 'y [m]')
        label = args.field + (' [-]' if not dimless else '')
        single.colorbar(im, ax=sax, label=label, shrink=0.8)
        single.tight_layout()
        single.savefig(os.path.join(args.out, 'snapshot_%s.png' % t), dpi=110)
        plt.close(single)
    for ax in axes.flat[len(times):]:
        ax.axis('off')
    big.colorbar(im, ax=axes.ravel().tolist(), label=args.field, shrink=0.8)
    big.savefig(os.path.join(args.out, 'snapshots.png'), dpi=110)
    plt.close(big)
    print('snapshots: %d times -> %s' % (len(times), args.out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
