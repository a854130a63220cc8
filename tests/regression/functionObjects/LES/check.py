# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Check PkSGS and strainRateStatistics against an independent computation.

The mesh is the case's uniform 24 x 16 x 1 grid (cyclic in x, no-slip walls
in y, empty in z), on which Gauss linear grad(U) is, cell by cell,
    dU/dx = (U[i+1] - U[i-1]) / (2 dx)              (periodic in i)
    dU/dy = (U_f(j+1/2) - U_f(j-1/2)) / dx,  U_f = mean of the two cells,
            U_f = 0 on the walls
so P = 2 nut S:S and |S| = sqrt(2 S:S) can be recomputed from the written U
and nut to round-off on every cell.  Also checks that every row of each
distribution table sums to 1 and equals the binning of the written P field
with the edges and weights the header states.

Also: automatic bands set again when P grows (the channel is driven by
fvOptions meanVelocityForce; each row is binned with the edges of its part of
the table), the alpha weighting/exclusion and cellZone of the post-processing
pass, the ready-made includes, the near-bed line sample and a laminar run
(no nut: P = 0, the table holds only "below" rows).

Usage: check.py <case dir> [-parallel | -3d]; exit 0 when all checks pass
(-parallel: only the checks at the written times, for a reconstructed run on
2 processors; -3d: the same checks on the 3D form of the case, 24 x 16 x 4
cells, cyclic also in z, where the gradient has a dU/dz = (U[k+1] - U[k-1]) /
(2 dx) part and S all nine components)."""
import glob
import os
import sys
import numpy as np

import blockTables
from regressionTools import read_internal_field, check, report, failures

NX, NY, DX, DEPTH = 24, 16, 1.0 / 16, 0.0625
NZ = 1                 # 4 in the 3D form (use3D)
N = NX * NY
V = DX * DX * DEPTH
TOL = 1e-10            # relative, round-off of 17-digit ASCII fields


def use3D():
    """The 3D form: 24 x 16 x 4 cells of side DX, cyclic in x and z."""
    global NZ, N, V
    NZ = 4
    N = NX * NY * NZ
    V = DX ** 3


def strain3D(U):
    """S:S per cell from Gauss linear gradient on the uniform 3D mesh."""
    u = U.reshape(NZ, NY, NX, 3)                 # blockMesh: x fastest, then y, z
    ddx = (np.roll(u, -1, axis=2) - np.roll(u, 1, axis=2)) / (2 * DX)
    ddz = (np.roll(u, -1, axis=0) - np.roll(u, 1, axis=0)) / (2 * DX)
    faces = np.zeros((NZ, NY + 1, NX, 3))        # faces j-1/2, walls = 0
    faces[:, 1:NY] = 0.5 * (u[:, 1:] + u[:, :-1])
    ddy = (faces[:, 1:] - faces[:, :-1]) / DX
    G = np.stack([ddx, ddy, ddz], axis=-2)       # G[..., i, j] = d u_j / d x_i
    S = 0.5 * (G + np.swapaxes(G, -1, -2))
    return np.sum(S * S, axis=(-1, -2)).ravel()


def strain(U):
    """S:S per cell from Gauss linear gradient on the uniform mesh."""
    if NZ > 1:
        return strain3D(U)
    u = U[:, :2].reshape(NY, NX, 2)
    ddx = (np.roll(u, -1, axis=1) - np.roll(u, 1, axis=1)) / (2 * DX)
    faces = np.zeros((NY + 1, NX, 2))            # faces j-1/2, walls = 0
    faces[1:NY] = 0.5 * (u[1:] + u[:-1])
    ddy = (faces[1:] - faces[:-1]) / DX
    # G[i][j] = d u_j / d x_i
    Sxx = ddx[..., 0]
    Syy = ddy[..., 1]
    Sxy = 0.5 * (ddx[..., 1] + ddy[..., 0])
    return (Sxx ** 2 + Syy ** 2 + 2 * Sxy ** 2).ravel()


def bins(P, w, edges):
    """Fractions below / bands / above (bands: edge(i-1) <= P < edge(i))."""
    k = np.searchsorted(edges, P, side='right')   # 0: below, n+1: above
    k[~(P >= edges[0])] = 0
    f = np.bincount(k, weights=w, minlength=len(edges) + 1)
    return f / f.sum()


def table(case, name, fname):
    """The Table (tools/blockTables.py) postProcessing/name/*/fname."""
    paths = glob.glob(os.path.join(case, 'postProcessing', name, '*', fname))
    if len(paths) != 1:
        failures.append('table ' + name)
        print('FAIL: table %s/%s not found (or several)' % (name, fname))
        return blockTables.Table(['Time'], [])
    return blockTables.read(paths[0])


def fractions(t):
    """The columns of a distribution table but Time (below, bands, above),
    rows x columns."""
    a = t.array()
    return a[:, [t.index(n) for n in t.names if n != 'Time']]


def edges_of(header):
    for h in header:
        if h.startswith('edges'):
            return np.array([float(x) for x in h.split()[1:]])
    raise RuntimeError('no edges in header')


def segments(case, name):
    paths = glob.glob(os.path.join(case, 'postProcessing', name, '*',
                                   'PkSGSDistribution.dat'))
    return blockTables.parts(paths[0]) if len(paths) == 1 else []


def row_and_edges(parts, t):
    """The fractions at time t and the band edges they use."""
    for edges, part in parts:
        i = np.argmin(abs(part['Time'] - t))
        if abs(part['Time'][i] - t) < 1e-9:
            return fractions(part)[i], edges
    raise RuntimeError('no row at t = %g' % t)


def row_at(table, t):
    i = np.argmin(abs(table['Time'] - t))
    if abs(table['Time'][i] - t) > 1e-9:
        raise RuntimeError('no row at t = %g' % t)
    return table.records()[i]


def check_times(case, tag=''):
    """P, |S| averages and distributions at the written times against the
    independent recomputation; returns the written times."""
    times = sorted(d for d in os.listdir(case)
                   if os.path.isfile(os.path.join(case, d, 'PkSGS')))
    check(tag + 'number of written times with PkSGS', len(times), 2, 2)

    stat = table(case, 'strainRate1', 'strainRateStatistics.dat')
    check(tag + 'strainRate1 rows (one per time step)', len(stat), 20, 20)

    for t in times:
        t_ = tag + 't=' + t
        U = read_internal_field(os.path.join(case, t, 'U'), N)
        nut = read_internal_field(os.path.join(case, t, 'nut'), N)
        P = read_internal_field(os.path.join(case, t, 'PkSGS'), N)
        SS = strain(U)
        Pref = 2 * nut * SS
        scale = np.max(abs(Pref))
        check(t_ + ' max|P - 2 nut S:S| / max P (all cells)',
              np.max(abs(P - Pref)) / scale, 0, TOL)
        check(t_ + ' max P (must be a real LES field)', scale, 1e-4, 1)

        magS = np.sqrt(2 * SS)
        row = row_at(stat, float(t))
        check(t_ + ' fluidVolume', row['fluidVolume'] / (N * V) - 1, -TOL, TOL)
        check(t_ + ' mean|S| rel. error', row['mean(magS)'] / magS.mean() - 1,
              -TOL, TOL)
        check(t_ + ' max|S| rel. error', row['max(magS)'] / magS.max() - 1,
              -TOL, TOL)
        check(t_ + ' mean nut rel. error', row['mean(nut)'] / nut.mean() - 1,
              -TOL, TOL)
        check(t_ + ' mean P rel. error', row['mean(PkSGS)'] / Pref.mean() - 1,
              -TOL, TOL)

        for name in ('PkSGS1', 'PkSGSgrowing'):
            row, edges = row_and_edges(segments(case, name), float(t))
            check('%s %s distribution vs independent binning' % (t_, name),
                  np.max(abs(row - bins(P, np.ones(N), edges))), 0, 1e-12)
    return times, stat


def main(case):
    times, stat = check_times(case)

    # Automatic bands are set again when the max is reached (P grows here)
    for name, headroom, decades in (('PkSGS1', 10, 4),
                                    ('PkSGSgrowing', 1.05, 3)):
        parts = segments(case, name)
        allRows = np.vstack([fractions(r) for _, r in parts])
        check(name + ' rows (one per time step)', len(allRows), 20, 20)
        check(name + ' max |row sum - 1|',
              np.max(abs(allRows.sum(axis=1) - 1)), 0, 1e-12)
        check(name + ' max fraction above the automatic max',
              max(np.max(r['above']) for _, r in parts), 0, 0)
        check(name + ' band sets (P_max grows 11x)', len(parts),
              2 if headroom == 10 else 5, 2 if headroom == 10 else 20)
        for edges, _ in parts:
            ratio = edges[-1] / edges[0]
            if abs(ratio / 10 ** decades - 1) > 1e-9:
                check(name + ' edges max/min = 10^decades', ratio, 0, 0)

    # The ready-made includes etc/caseDicts/lesStatistics, nearBedVelocity
    rows = table(case, 'PkSGS', 'PkSGSDistribution.dat')
    check('lesStatistics PkSGS rows', len(rows), 20, 20)
    if len(rows):
        check('lesStatistics PkSGS max |row sum - 1|',
              np.max(abs(fractions(rows).sum(axis=1) - 1)), 0, 1e-12)
    rows = table(case, 'strainRate', 'strainRateStatistics.dat')
    check('lesStatistics strainRate rows', len(rows), 20, 20)
    if len(rows) and len(stat):
        check('lesStatistics strainRate = strainRate1',
              np.max(abs(rows.array() - stat.array())), 0, 0)
    for t in times:
        path = os.path.join(case, 'postProcessing', 'nearBed', t,
                            'nearBed_U.xy')
        if not os.path.isfile(path):
            check('nearBed sample file at t=' + t, 0, 1, 1)
            continue
        # OpenFOAM's raw sample set: no header line
        line = blockTables.read(path, names=['x', 'y', 'z', 'U_x', 'U_y', 'U_z'])
        U = read_internal_field(os.path.join(case, t, 'U'), N)
        row1 = U[NX:2 * NX]                     # cells of row j = 1
        check('nearBed t=%s points' % t, len(line), NX, NX)
        check('nearBed t=%s max|x - cell centre|' % t,
              np.max(abs(line['x'] - (np.arange(NX) + 0.5) * DX)), 0, 1e-12)
        check('nearBed t=%s max|U - cell U| (cell interpolation)' % t,
              max(np.max(abs(line['U_x'] - row1[:, 0])),
                  np.max(abs(line['U_y'] - row1[:, 1]))), 0, 1e-12)

    # Post-processing pass with a solid fraction and a cellZone
    t = times[-1]
    phi = read_internal_field(os.path.join(case, t, 'alpha.solid'), N)
    P = read_internal_field(os.path.join(case, t, 'PkSGS'), N)
    U = read_internal_field(os.path.join(case, t, 'U'), N)
    nut = read_internal_field(os.path.join(case, t, 'nut'), N)
    magS = np.sqrt(2 * strain(U))
    check('solid cells in the alpha field', np.sum(phi > 0.999), 10, N)

    for name, w, n in [('PkSGSvolume', V * (1 - phi), 8),
                       ('PkSGSexclude', (phi < 0.5).astype(float), 10)]:
        rows = table(case, name, 'PkSGSDistribution.dat')
        if not len(rows):
            continue
        e = edges_of(rows.comments)
        last = fractions(rows)[-1]
        check(name + ' number of bands', len(e) - 1, n, n)
        check(name + ' |row sum - 1|', abs(last.sum() - 1), 0, 1e-12)
        check(name + ' vs independent binning',
              np.max(abs(last - bins(P, w, e))), 0, 1e-12)

    w = 1 - phi
    rows = table(case, 'strainRateFluid', 'strainRateStatistics.dat')
    if len(rows):
        last = rows.last()
        for what, key, ref in (('fluidVolume', 'fluidVolume', V * w.sum()),
                               ('mean|S|', 'mean(magS)', np.sum(w * magS) / w.sum()),
                               ('mean nut', 'mean(nut)', np.sum(w * nut) / w.sum())):
            check('fluid-weighted %s rel. error' % what, last[key] / ref - 1,
                  -TOL, TOL)
        check('fluid-weighted mean|S| differs from the plain mean',
              abs(last['mean(magS)'] / magS.mean() - 1), 1e-3, 1)

    # Laminar run: no nut field
    lam = os.path.join(case, 'laminar')
    rows = table(lam, 'PkSGS1', 'PkSGSDistribution.dat')
    check('laminar: PkSGS rows (5 steps)', len(rows), 5, 5)
    if len(rows):
        check('laminar: PkSGS columns Time below', len(rows.names), 2, 2)
        check('laminar: all weight below', np.min(rows['below']), 1, 1)
        check('laminar: header says no bands',
              float(any('no automatic bands' in h for h in rows.comments)), 1, 1)
    rows = table(lam, 'strainRate1', 'strainRateStatistics.dat')
    if len(rows):
        check('laminar: mean nut, mean P',
              max(np.max(abs(rows['mean(nut)'])), np.max(abs(rows['mean(PkSGS)']))), 0, 0)
        check('laminar: mean|S| > 0', np.min(rows['mean(magS)']), 0.1, 100)

    i, j = np.meshgrid(np.arange(NX), np.arange(NY))
    x, y = ((i.ravel() + 0.5) * DX, (j.ravel() + 0.5) * DX)
    zone = (x > 0.3) & (x < 0.9) & (y > 0.2) & (y < 0.7)
    rows = table(case, 'strainRateZone', 'strainRateStatistics.dat')
    if len(rows):
        last = rows.last()
        check('cellZone volume rel. error',
              last['fluidVolume'] / (V * zone.sum()) - 1, -TOL, TOL)
        check('cellZone mean|S| rel. error',
              last['mean(magS)'] / magS[zone].mean() - 1, -TOL, TOL)
        check('cellZone max|S| rel. error',
              last['max(magS)'] / magS[zone].max() - 1, -TOL, TOL)

    return report('checks')


if __name__ == '__main__':
    if len(sys.argv) > 2 and sys.argv[2] == '-3d':
        use3D()
        check_times(sys.argv[1], '3D: ')
        sys.exit(report('3D checks'))
    if len(sys.argv) > 2 and sys.argv[2] == '-parallel':
        # a run on 2 processors, reconstructed: the same exact agreement
        check_times(sys.argv[1], 'parallel: ')
        sys.exit(report('parallel checks'))
    sys.exit(main(sys.argv[1]))
