# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Pictures of the block shapes: the elements of each shape report that the
solver writes at the start (postProcessing/blockShapes/<shape>.dat, written
by blockBuilder::shapeReports), drawn as shaded circles in four views (3D:
along x, y, z and an oblique one; 2D: the x-y plane), with the shape's
source, element count, volume and, for a shape filled from STL, the
difference of its volume to the surface's, in the title.

    python3 shapePicture.py CASE [-o DIR]

writes DIR/<shape>.png for every report (DIR: the reports' folder).  Needs
numpy and matplotlib (Agg backend, no display).
"""
import argparse
import glob
import os
import sys

import numpy as np


def readReport(path):
    """(header lines, elements as an n x 4 array x y z radius)"""
    header, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                header.append(line[1:].strip())
            elif line.strip():
                rows.append([float(v) for v in line.split()])
    return header, np.array(rows).reshape(-1, 4)


def headerValue(header, key):
    for h in header:
        if h.startswith(key + ' '):
            return h[len(key) + 1:]
    return None


def drawView(ax, els, view, title):
    """Orthographic view along the unit vector `view`: circles of the
    elements, far ones first, shaded by depth"""
    view = np.asarray(view, float)
    view /= np.linalg.norm(view)
    up = np.array([0, 0, 1.0]) if abs(view[2]) < 0.9 else np.array([0, 1.0, 0])
    e1 = np.cross(up, view)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(view, e1)
    xy = np.c_[els[:, :3] @ e1, els[:, :3] @ e2]
    depth = els[:, :3] @ view
    order = np.argsort(depth)
    span = np.ptp(depth) if len(depth) > 1 else 1.0
    from matplotlib.patches import Circle
    for i in order:
        shade = 0.35 + 0.55*((depth[i] - depth.min())/span if span > 0 else 1)
        ax.add_patch(Circle(xy[i], els[i, 3], facecolor=(shade, shade*0.85, 0.55*shade),
                            edgecolor='k', linewidth=0.3))
    R = np.max(np.abs(xy).max(axis=1) + els[:, 3])
    ax.set_xlim(-R, R)
    ax.set_ylim(-R, R)
    ax.set_aspect('equal')
    ax.set_title(title, fontsize=8)
    ax.tick_params(labelsize=6)


def picture(path, outDir):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    header, els = readReport(path)
    name = os.path.splitext(os.path.basename(path))[0]
    nDim = 2 if (headerValue(header, 'nDim') or '3').startswith('2') else 3
    source = headerValue(header, 'shape ' + name + ':') or ''
    volume = headerValue(header, 'volume') or ''
    surface = headerValue(header, 'surfaceVolume')

    if nDim == 2:
        fig, axes = plt.subplots(1, 1, figsize=(4, 4))
        drawView(axes, els, (0, 0, -1), 'x-y plane')
    else:
        fig, axes = plt.subplots(1, 4, figsize=(12, 3.4))
        for ax, (v, t) in zip(axes, [((1, 0, 0), 'along x'), ((0, 1, 0), 'along y'),
                                     ((0, 0, 1), 'along z'), ((1, 0.7, 0.5), 'oblique')]):
            drawView(ax, els, v, t)
    title = '%s: %s; %d elements; volume %s' % (name, source, len(els), volume.split(' ')[0])
    if surface:
        title += '; surface ' + surface
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    out = os.path.join(outDir, name + '.png')
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case')
    ap.add_argument('-o', dest='out', default=None)
    a = ap.parse_args()
    reports = sorted(glob.glob(os.path.join(a.case, 'postProcessing', 'blockShapes', '*.dat')))
    if not reports:
        sys.exit('shapePicture: no postProcessing/blockShapes/*.dat in %s '
                 '(run the solver first)' % a.case)
    outDir = a.out or os.path.dirname(reports[0])
    os.makedirs(outDir, exist_ok=True)
    for r in reports:
        with open(r) as f:
            if not f.readline().startswith('# shape '):
                continue        # blocks.dat: the list of blocks
        print(picture(r, outDir))


if __name__ == '__main__':
    main()
