#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""End state of a block deposition run: are all blocks at rest, inside the
tank and not inside one another? And the mound's numbers.

Usage:
    depositCheck.py <case> [--rest-speed V] [--overlap F]

Reads the last rows of blockSystem's table,
postProcessing/blocks/*/blockState.dat (every block's centre, angle or
quaternion, velocity and angular velocity), the elements in each block's
frame and the scale L from the header of the blockKinematics table
(postProcessing/blockKinematics/*/blockKinematics.dat), the mesh bounds from
constant/polyMesh/points, and postProcessing/mound/*/depositProfile.dat
when present. Prints "key value" lines:

    nBlocks, nMoving        blocks, and those faster than V (default: the
                            case's restSpeed, else 0.005 m/s) or spinning
                            faster than V/L
    maxOverlapRatio         largest overlap between elements of different
                            blocks over the smaller radius
    nOutside                elements outside the tank (mesh bounds)
    centreStar, spreadStar  mean and standard deviation of the blocks'
                            centres along x, over L (where the deposit lies
                            and how far it spreads)
    peakHeightStar, peakPositionStar, footprintLeftStar, footprintRightStar,
    widthStar, reposeAngle, nInMound   (from the last row of depositProfile,
                            if any; lengths over L, positions along the bed
                            from its bedPoint)
    ok                      1 when nMoving = 0, nOutside = 0 and
                            maxOverlapRatio <= F (default 0.05), else 0
Exit status 0 when ok, 1 otherwise.
"""
import argparse
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blockTables                                      # noqa: E402
import plotBlockSettling as pbs                         # noqa: E402
from snapshots import all_blocks                         # noqa: E402


def mesh_bounds(case):
    with open(os.path.join(case, 'constant', 'polyMesh', 'points')) as f:
        text = f.read()
    j = text.index('(', text.index('}', text.index('FoamFile')))
    pts = np.array(re.findall(r'\(([^()]*)\)', text[j:]), dtype=object)
    xyz = np.array([[float(v) for v in p.split()] for p in pts])
    return xyz.min(axis=0), xyz.max(axis=0)


def rest_speed(case, default):
    try:
        with open(os.path.join(case, 'system', 'controlDict')) as f:
            m = re.search(r'^\s*restSpeed\s+([0-9.eE+-]+)\s*;', f.read(), re.M)
        return float(m.group(1)) if m else default
    except OSError:
        return default


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('case')
    p.add_argument('--rest-speed', type=float, default=None)
    p.add_argument('--overlap', type=float, default=0.05)
    args = p.parse_args(argv)
    case = args.case

    names, rows, elements = all_blocks(case)
    header = blockTables.blockKinematics(case).header
    L = float(header.get('L', 1.0))
    vRest = args.rest_speed or rest_speed(case, 0.005)

    time = rows[:, names.index('time')]
    tEnd = time[-1]
    last = rows[time == tEnd]

    circles, owner, moving = [], [], 0
    xs = last[:, names.index('x')]
    for row in last:
        b = int(row[names.index('block')])
        v = np.array([row[names.index(k)] for k in ('vx', 'vy', 'vz')])
        w = np.array([row[names.index(k)]
                      for k in ('omega_x', 'omega_y', 'omega_z')])
        if np.linalg.norm(v) > vRest or np.linalg.norm(w)*L > vRest:
            moving += 1
        el = elements[b]
        centre = np.array([row[names.index(k)] for k in 'xyz'])
        for pos, r in zip(centre + pbs.rotate(names, row, el[:, :3]),
                          el[:, 3]):
            circles.append((pos, r))
            owner.append(b)

    lo, hi = mesh_bounds(case)
    nDim = int(float(header.get('nDim', 3)))
    outside = 0
    for pos, r in circles:
        for c in range(nDim):
            if pos[c] - r < lo[c] - 1e-12 or pos[c] + r > hi[c] + 1e-12:
                # contact overlap with a wall is allowed up to the bound
                if (lo[c] - (pos[c] - r) > args.overlap*r
                        or (pos[c] + r) - hi[c] > args.overlap*r):
                    outside += 1
                    break

    pos = np.array([c[0] for c in circles])
    rad = np.array([c[1] for c in circles])
    own = np.array(owner)
    worst = 0.0
    for i in range(len(circles)):
        d = np.linalg.norm(pos[i + 1:] - pos[i], axis=1)
        other = own[i + 1:] != own[i]
        ov = (rad[i + 1:] + rad[i] - d)/np.minimum(rad[i + 1:], rad[i])
        ov = ov[other]
        if ov.size:
            worst = max(worst, ov.max())

    out = [('time', tEnd), ('nBlocks', len(last)), ('nMoving', moving),
           ('maxOverlapRatio', worst), ('nOutside', outside),
           ('centreStar', xs.mean()/L), ('spreadStar', xs.std()/L)]
    try:
        h, _, dn, dr = pbs.joined_table(case, 'depositProfile.dat')
        if dr is not None and len(dr):
            for key, col in (('peakHeightStar', 'peakHeight'),
                             ('peakPositionStar', 'peakPosition'),
                             ('footprintLeftStar', 'footprintLeft'),
                             ('footprintRightStar', 'footprintRight'),
                             ('widthStar', 'width'),
                             ('reposeAngle', 'reposeAngle'),
                             ('nInMound', 'nInMound')):
                if col in dn:
                    val = dr[-1, dn.index(col)]
                    if key.endswith('Star'):
                        val /= L
                    out.append((key, val))
    except pbs.MissingData:
        pass
    ok = moving == 0 and outside == 0 and worst <= args.overlap
    out.append(('ok', int(ok)))
    for k, v in out:
        print('%-18s %s' % (k, v))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
