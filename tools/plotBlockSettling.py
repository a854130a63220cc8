#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Figures of a blockSettling run (the paper's Fig. 3-7) from the tables that
libblockFunctionObjects and OpenFOAM's sets sampling write.

Usage:
    plotBlockSettling.py <case> [<case2>] --what WHAT[,WHAT...] --out DIR
        WHAT: trajectory | tilt | spectrum | pksgs | nearbed | mound | all

Reads, in <case>/postProcessing/<name>/<startTime>/ (every start time of a
restarted run is joined; later start times replace the rows they overlap):
    blocks/<start>/blockState.dat   trajectory, tilt (blockSystem's table:
                                position, angle or quaternion, every step)
    blockKinematics.dat         the blocks' elements (its '# element' header
                                lines) for the outlines; the scales L, U, T
    strainRateStatistics.dat    spectrum
    PkSGSDistribution.dat       pksgs
    <name>/<time>/*_U.xy        nearbed (etc/caseDicts/nearBedVelocity)
    depositProfile.dat and <name>/<time>/profile.dat    mound

Axes are in the paper's dimensionless units: lengths by the block length L,
time by T = L/U, velocity by U = sqrt((rho_p/rho_l - 1) |g| L), frequency
by 1/T, P_kSGS by U^3/L.  The scales come from the blockKinematics (or
depositProfile) header; --L and --U give them for a case without blocks
(otherwise the axes stay dimensional and say so).

Figures (PNG in DIR):
    trajectory.png  block outline (its elements' circles) drawn at
                    --snapshots instants along its path (x/L, y/L), every
                    case in its own colour
    tilt.png        tilt angle over t/T (2D: the block's angle; 3D: the
                    rotation angle 2 acos|qw| of its quaternion)
    spectrum.png    power spectral density of the region-averaged |S|
                    (mean(magS)), Welch: --segments Hann windows with 50 %
                    overlap (each 2/(segments+1) of the record), mean
                    removed, resampled to the median step; over f T
    pksgs.png       fraction of cells per band of P_kSGS over t/T (map) and
                    the distributions at four instants
    nearbed.png     u/U and v/U along the near-bed line (x/L) at --time
                    (default: the latest)
    mound.png       deposit envelope H/L over s/L at --time (default latest),
                    with peak height, width and repose angle
Options: --block B (block of trajectory/tilt, default 0), --snapshots N
(default 12), --tmin T* (spectrum: skip t/T < T*), --segments N (default 4),
--time NAME, --label A,B (legend names), --L, --U.
"""
import argparse
import glob
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt            # noqa: E402
from matplotlib.collections import PatchCollection   # noqa: E402
from matplotlib.patches import Circle      # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blockTables                         # noqa: E402

WHATS = ['trajectory', 'tilt', 'spectrum', 'pksgs', 'nearbed', 'mound']
COLOURS = ['tab:blue', 'tab:red', 'tab:green', 'tab:purple']


class MissingData(Exception):
    pass


# ----------------------------------------------------------------- reading
# (tools/blockTables.py: every table by column name, joined over the start
# times of a continued run)
_float = blockTables.start_time  # a time folder's name as a number, or None


def read_table(path):
    """(header dict, header lines, column names, rows) of a postProcessing
    table written by OpenFOAM's writeFile."""
    t = blockTables.read(path)
    return t.header, t.comments, t.names, t.array()


def start_dirs(case, filename):
    """The files postProcessing/<name>/<start>/<filename>, grouped by
    function object name: {name: [paths sorted by start time]}."""
    out = {}
    base = os.path.join(case, 'postProcessing')
    for name in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        paths = [p for _, p in blockTables.segments(os.path.join(base, name),
                                                    filename)]
        if paths:
            out[name] = paths
    return out


def joined_table(case, filename, name=None):
    """A table joined over the start times of a restarted run (later start
    times replace the rows they overlap): (header, lines, names, rows)."""
    try:
        t = blockTables.table(case, filename, name)
    except blockTables.MissingData as e:
        raise MissingData(str(e))
    return t.header, t.comments, t.names, t.array()


def column(names, rows, key):
    if names is None or key not in names:
        raise MissingData('column %s not in table (%s)' % (key, names))
    return rows[:, names.index(key)]


def scales(case, args):
    """(L, U, T, dimensionless?) from the block tables' headers or
    --L/--U."""
    L = U = None
    for fname in ('blockKinematics.dat', 'depositProfile.dat'):
        try:
            h = joined_table(case, fname)[0]
        except MissingData:
            continue
        if 'L' in h and 'U' in h:
            L, U = float(h['L']), float(h['U'])
            break
    if args.L:
        L = args.L
    if args.U:
        U = args.U
    if L and U:
        return L, U, L / U, True
    return 1.0, 1.0, 1.0, False


def label_of(case, i, args):
    if args.label:
        labels = args.label.split(',')
        if i < len(labels):
            return labels[i]
    return os.path.basename(os.path.normpath(case))


def time_dir(base, want):
    """The time folder under base: want (name) or the latest."""
    times = [d for d in os.listdir(base) if _float(d) is not None
             and os.path.isdir(os.path.join(base, d))]
    if not times:
        raise MissingData('no time folders in ' + base)
    if want is not None:
        if want not in times:
            raise MissingData('%s: no time %s (have %s)' % (base, want,
                                                           sorted(times)))
        return want
    return max(times, key=float)


# ---------------------------------------------------------- block geometry
def block_rows(case, block):
    """(names, rows, elements (n, 4)) of one block: its rows of
    blockSystem's table (blockState.dat: time, x y z, angle or qw qx qy qz,
    ...) and its elements from the blockKinematics header."""
    try:
        state = blockTables.blockState(case).where(block=block)
        elements = blockTables.elements(blockTables.blockKinematics(case))
    except blockTables.MissingData as e:
        raise MissingData(str(e))
    if not len(state):
        raise MissingData('%s: no rows of block %d' % (case, block))
    el = elements.get(block, [])
    return state.names, state.array(), np.array(el).reshape(-1, 4)


def rotate(names, row, offsets):
    """World offsets of the body-frame offsets for one row."""
    if 'angle' in names:
        a = np.radians(row[names.index('angle')])
        c, s = np.cos(a), np.sin(a)
        R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    else:
        w, x, y, z = (row[names.index(k)] for k in ('qw', 'qx', 'qy', 'qz'))
        R = np.array([
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    return offsets @ R.T


def tilt(names, rows):
    if 'angle' in names:
        # unwrapped again: a restarted run starts its angles in (-180, 180]
        return np.degrees(np.unwrap(np.radians(column(names, rows, 'angle'))))
    qw = np.clip(abs(column(names, rows, 'qw')), 0, 1)
    return np.degrees(2 * np.arccos(qw))


# ------------------------------------------------------------------ figures
def units(dimless, star, plain):
    return star if dimless else plain


def finish(fig, axes, out, name):
    """Grid and legend on each axis, then write out/name.png."""
    for ax in axes:
        ax.grid(alpha=0.3, which='both')
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name + '.png'), dpi=130)
    plt.close(fig)


def fig_trajectory(cases, args, out):
    fig, ax = plt.subplots(figsize=(6, 8))
    for i, case in enumerate(cases):
        L, U, T, dl = scales(case, args)
        names, rows, el = block_rows(case, args.block)
        t = column(names, rows, 'time')
        x = np.stack([column(names, rows, k) for k in 'xyz'], axis=1)
        colour = COLOURS[i % len(COLOURS)]
        ax.plot(x[:, 0] / L, x[:, 1] / L, '-', lw=0.8, color=colour,
                label=label_of(case, i, args))
        picks = np.unique(np.linspace(0, len(rows) - 1,
                                      args.snapshots).round().astype(int))
        for k in picks:
            c = x[k] + rotate(names, rows[k], el[:, :3])
            patches = [Circle((p[0] / L, p[1] / L), r / L)
                       for p, r in zip(c, el[:, 3])]
            ax.add_collection(PatchCollection(
                patches, facecolor=colour, edgecolor='k', lw=0.4,
                alpha=0.45))
            if i == 0:
                ax.annotate('%.3g' % (t[k] / T), (x[k, 0] / L, x[k, 1] / L),
                            xytext=(12, 0), textcoords='offset points',
                            fontsize=7, va='center')
    ax.set_aspect('equal')
    ax.autoscale_view()
    ax.set_xlabel(units(dl, 'x / L', 'x [m]'))
    ax.set_ylabel(units(dl, 'y / L', 'y [m]'))
    ax.set_title('Block %d: positions at %d instants (labels: %s)'
                 % (args.block, args.snapshots, units(dl, 't/T', 't [s]')),
                 fontsize=9)
    finish(fig, [ax], out, 'trajectory')


def fig_tilt(cases, args, out):
    fig, ax = plt.subplots(figsize=(7, 3.5))
    for i, case in enumerate(cases):
        L, U, T, dl = scales(case, args)
        names, rows, _ = block_rows(case, args.block)
        ax.plot(column(names, rows, 'time') / T, tilt(names, rows),
                color=COLOURS[i % 4],
                label=label_of(case, i, args))
    ax.set_xlabel(units(dl, 't / T  (T = L/U)', 't [s]'))
    ax.set_ylabel('tilt angle [deg]')
    ax.set_title('Block %d tilt' % args.block, fontsize=9)
    ax.axhline(0, color='k', lw=0.5)
    finish(fig, [ax], out, 'tilt')


def welch(t, s, segments):
    """One-sided PSD of s(t) (resampled to uniform steps), Hann windows of
    len/segments samples with 50 % overlap, mean removed."""
    dt = np.median(np.diff(t))
    tu = np.arange(t[0], t[-1] + 0.5 * dt, dt)
    su = np.interp(tu, t, s)
    n = len(su)
    nseg = max(8, int(2 * n / (segments + 1)))
    nseg = min(nseg, n)
    step = max(1, nseg // 2)
    w = np.hanning(nseg)
    scale = 1.0 / (np.sum(w ** 2) / dt)
    psd, count = 0, 0
    for start in range(0, n - nseg + 1, step):
        seg = su[start:start + nseg]
        seg = (seg - seg.mean()) * w
        spec = np.abs(np.fft.rfft(seg)) ** 2 * scale
        spec[1:-1] *= 2
        psd = psd + spec
        count += 1
    f = np.fft.rfftfreq(nseg, dt)
    return f[1:], (psd / count)[1:], count


def fig_spectrum(cases, args, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for i, case in enumerate(cases):
        L, U, T, dl = scales(case, args)
        _, _, names, rows = joined_table(case, 'strainRateStatistics.dat')
        t = column(names, rows, 'Time')
        s = column(names, rows, 'mean(magS)')
        keep = t / T >= (args.tmin or -np.inf)
        t, s = t[keep], s[keep]
        if len(t) < 16:
            raise MissingData('%s: only %d samples of |S|' % (case, len(t)))
        f, p, nw = welch(t, s * T, args.segments)
        ax.loglog(f * T, p / T, color=COLOURS[i % 4],
                  label='%s (%d windows)' % (label_of(case, i, args), nw))
    ax.set_xlabel(units(dl, 'f T', 'f [Hz]'))
    ax.set_ylabel(units(dl, 'PSD of <|S|> T   [per unit f T]',
                        'PSD of <|S|> [1/s^2 / Hz]'))
    ax.set_title('Power spectrum of the averaged resolved |S|', fontsize=9)
    finish(fig, [ax], out, 'spectrum')


class Distribution(object):
    """The rows of one band set of a PkSGS distribution table: time, below,
    bands (rows x bands), above, by column name."""

    def __init__(self, names, rows):
        col = names.index
        self.names, self.rows = names, rows
        self.time = rows[:, col('Time')]
        self.below = rows[:, col('below')]
        self.above = rows[:, col('above')]
        self.bands = rows[:, [col(n) for n in names if n.startswith('band')]]

    def before(self, t0):
        """The rows before t0."""
        return Distribution(self.names, self.rows[self.time < t0])

    def __len__(self):
        return len(self.rows)


def pksgs_parts(case):
    """(edges, Distribution) parts of PkSGSDistribution.dat over the start
    times of a restarted run (later start times replace the rows they
    overlap)."""
    found = start_dirs(case, 'PkSGSDistribution.dat')
    parts = []
    for name in sorted(found):
        for p in found[name]:
            new = [(e, Distribution(t.names, t.array()))
                   for e, t in blockTables.parts(p) if e is not None]
            if new:
                t0 = new[0][1].time[0]
                parts = [(e, d.before(t0)) for e, d in parts]
                parts = [(e, d) for e, d in parts if len(d)] + new
        if parts:
            return parts
    raise MissingData(case + ': no PkSGSDistribution.dat with bands and rows')


def fig_pksgs(cases, args, out):
    case = cases[0]
    L, U, T, dl = scales(case, args)
    parts = pksgs_parts(case)
    Pscale = U ** 3 / L
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
    logb = all(e[0] > 0 and np.allclose(np.diff(np.log(e)),
                                        np.log(e[1] / e[0])) for e, _ in parts)
    vmax = max(np.max(d.bands) for _, d in parts)
    allRows = []
    for j, (edges, d) in enumerate(parts):
        t = d.time / T
        nxt = parts[j + 1][1].time[0] / T if j + 1 < len(parts) else None
        step = (t[-1] - t[-2]) if len(t) > 1 else (
            (nxt - t[0]) if nxt else 1.0)
        tt = np.concatenate([t, [nxt if nxt else t[-1] + step]])
        mesh = a1.pcolormesh(tt, edges / Pscale, d.bands.T,
                             cmap='viridis', shading='flat', vmin=0,
                             vmax=vmax)
        for k in range(len(d)):
            allRows.append((edges, (d.time[k], d.below[k], d.bands[k],
                                    d.above[k])))
    if logb:
        a1.set_yscale('log')
    a1.set_ylim(min(e[0] for e, _ in parts) / Pscale,
                max(e[-1] for e, _ in parts) / Pscale)
    a1.set_xlim(parts[0][1].time[0] / T, tt[-1])
    fig.colorbar(mesh, ax=a1, label='fraction of cells')
    a1.set_xlabel(units(dl, 't / T', 't [s]'))
    a1.set_ylabel(units(dl, 'P_kSGS L / U^3', 'P_kSGS [m^2/s^3]'))
    a1.set_title('Distribution of P_kSGS over the cells (%s%s)'
                 % (label_of(case, 0, args),
                    ', %d band sets' % len(parts) if len(parts) > 1 else ''),
                 fontsize=9)
    picks = np.unique(np.linspace(0, len(allRows) - 1, 4).round().astype(int))
    for j, k in enumerate(picks):
        edges, (time, below, bands, above) = allRows[k]
        centres = (np.sqrt(edges[1:] * edges[:-1]) if logb
                   else 0.5 * (edges[1:] + edges[:-1]))
        a2.plot(centres / Pscale, bands, 'o-', ms=3,
                color=plt.cm.plasma(j / max(1, len(picks) - 1) * 0.85),
                label='%s (below %.2g, above %.2g)'
                % (('t/T = %.3g' % (time / T)) if dl else
                   ('t = %.3g s' % time), below, above))
    if logb:
        a2.set_xscale('log')
    a2.set_xlabel(a1.get_ylabel())
    a2.set_ylabel('fraction of cells in the band')
    finish(fig, [a2], out, 'pksgs')


def nearbed_file(case, want):
    files = glob.glob(os.path.join(case, 'postProcessing', '*', '*',
                                   '*_U.xy'))
    if not files:
        raise MissingData(case + ': no postProcessing/*/<time>/*_U.xy')
    base = os.path.dirname(os.path.dirname(sorted(files)[0]))
    t = time_dir(base, want)
    f = sorted(glob.glob(os.path.join(base, t, '*_U.xy')))
    if not f:
        raise MissingData('%s: no *_U.xy at time %s' % (base, t))
    return f[0], t


def fig_nearbed(cases, args, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    for i, case in enumerate(cases):
        L, U, T, dl = scales(case, args)
        path, t = nearbed_file(case, args.time)
        try:
            d = blockTables.rawSet(path, 'U')
            d.col('U_y')
        except blockTables.MissingData:
            raise MissingData(path + ': expected columns x y z Ux Uy Uz')
        lab = label_of(case, i, args)
        tl = ('t/T = %.3g' % (float(t) / T)) if dl else ('t = %s s' % t)
        ax.plot(d['x'] / L, d['U_x'] / U, '-', color=COLOURS[i % 4],
                label='%s horizontal u (%s)' % (lab, tl))
        ax.plot(d['x'] / L, d['U_y'] / U, '--', color=COLOURS[i % 4],
                label='%s vertical v' % lab)
        height = np.median(d['y'])
    ax.axhline(0, color='k', lw=0.5)
    ax.set_xlabel(units(dl, 'x / L', 'x [m]'))
    ax.set_ylabel(units(dl, 'velocity / U', 'velocity [m/s]'))
    ax.set_title('Near-bed velocity along y = %.3g %s'
                 % (height / L, units(dl, 'L', 'm')), fontsize=9)
    finish(fig, [ax], out, 'nearbed')


def fig_mound(cases, args, out):
    fig, ax = plt.subplots(figsize=(8, 4))
    for i, case in enumerate(cases):
        L, U, T, dl = scales(case, args)
        files = glob.glob(os.path.join(case, 'postProcessing', '*', '*',
                                       'profile.dat'))
        if not files:
            raise MissingData(case + ': no postProcessing/*/<time>/profile.dat')
        base = os.path.dirname(os.path.dirname(files[0]))
        t = time_dir(base, args.time)
        prof = blockTables.read(os.path.join(base, t, 'profile.dat'))
        colour = COLOURS[i % 4]
        text = label_of(case, i, args)
        try:
            _, _, names, rows = joined_table(case, 'depositProfile.dat',
                                             os.path.basename(base))
            r = rows[np.argmin(abs(column(names, rows, 'Time') - float(t)))]
            g = dict(zip(names, r))
            u = units(dl, 'L', 'm')
            text += ': peak %.3g %s, width %.3g %s, repose %.1f deg ' \
                '(%d at rest)' % (g['peakHeight'] / L, u, g['width'] / L, u,
                                  g['reposeAngle'], g['nAtRest'])
        except (MissingData, KeyError, ValueError):
            pass
        if len(prof):
            # samples are bin centres: close the outline on the bed at the
            # footprint's ends (half a sample beyond the first and last)
            ps, pH = prof['s'], prof['H']
            h = 0.5 * (ps[1] - ps[0]) if len(prof) > 1 else 0
            sx = np.concatenate([[ps[0] - h], ps, [ps[-1] + h]]) / L
            sh = np.concatenate([[0], pH, [0]]) / L
            ax.fill_between(sx, sh, color=colour, alpha=0.35)
            ax.plot(sx, sh, color=colour, label=text)
        else:
            ax.plot([], [], color=colour, label=text + ' (no blocks at rest)')
    ax.set_aspect('equal', adjustable='datalim')
    ax.set_xlabel(units(dl, 's / L (along the bed)', 's [m]'))
    ax.set_ylabel(units(dl, 'H / L', 'H [m]'))
    ax.set_title('Deposit profile (t = %s)' % t, fontsize=9)
    finish(fig, [ax], out, 'mound')


FIGURES = {'trajectory': fig_trajectory, 'tilt': fig_tilt,
           'spectrum': fig_spectrum, 'pksgs': fig_pksgs,
           'nearbed': fig_nearbed, 'mound': fig_mound}


def main(argv=None):
    p = argparse.ArgumentParser(
        description=__doc__.split('\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='\n'.join(__doc__.split('\n')[1:]))
    p.add_argument('cases', nargs='+', help='case folder(s), at most 4')
    p.add_argument('--what', default='all')
    p.add_argument('--out', required=True)
    p.add_argument('--block', type=int, default=0)
    p.add_argument('--snapshots', type=int, default=12)
    p.add_argument('--tmin', type=float, default=None)
    p.add_argument('--segments', type=int, default=4)
    p.add_argument('--time', default=None)
    p.add_argument('--label', default=None)
    p.add_argument('--L', type=float, default=None)
    p.add_argument('--U', type=float, default=None)
    args = p.parse_args(argv)

    what = WHATS if args.what == 'all' else args.what.split(',')
    bad = [w for w in what if w not in FIGURES]
    if bad or len(args.cases) > 4:
        p.error('unknown --what %s (choose from %s, all)' % (bad, WHATS)
                if bad else 'at most 4 cases')
    os.makedirs(args.out, exist_ok=True)
    status = 0
    for w in what:
        try:
            FIGURES[w](args.cases, args, args.out)
            print('plotBlockSettling: wrote %s' % os.path.join(args.out,
                                                                w + '.png'))
        except MissingData as e:
            print('plotBlockSettling: %s: skipped: %s' % (w, e))
            if args.what != 'all':
                status = 1
    return status


if __name__ == '__main__':
    sys.exit(main())
