#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Table and plot of the added-mass benchmark (addedMass/Allrun).

Usage: addedMassTable.py WORK "machine line" DT0

DT0: the time step of the main table and the figure (Allrun's first -dt).

Reads WORK/runs (lines: name exitCode wallSeconds) and each case
WORK/<name> (benchCase as makeCase wrote it, log.blockMesh,
log.blockSettlingFoam, postProcessing/blocks/0/blockState.dat through
blockTables); writes addedMass.md, addedMass.csv and addedMass.png in the
current folder.

Measures, with t_k = k deltaT and vy the disk's vertical velocity at the end
of step k (released from rest at t = 0), each over the inviscid
a0 = (rho_f - rho_s) g / (rho_s + C_a rho_f), C_a = 1 (signed as vy):
    a/a0    slope of the least-squares line vy = a t + b through k = 1..5
    a1/a0   vy(t_1)/t_1   (the first step)
    a5/a0   vy(t_5)/t_5   (the mean acceleration over the first 5 steps)
    e       (R + 1)(a0/a - 1): the inertia the acceleration implies beyond
            the disk's and the potential flow's, in liquid masses of the
            disk's volume (R = rho_s/rho_f); e N is that per cell of
            diameter, constant if e is of first order in h = d/N
Per resolution, a least-squares line e = e_f + e_s R over the ratios splits
that inertia into a part that scales with the liquid's density (e_f, in
liquid masses of the disk's volume) and one with the solid's (e_s, a
fraction of the disk's mass). Per ratio, the first-order extrapolation
2 a(2N) - a(N) of the two finest resolutions, and the observed order
log2((a(N) - a(2N))/(a(2N) - a(4N))) when three are there.
"""
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt

import blockTables

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'common'))
import benchTools as bt

G = 9.81
NFIT = 5


def readRun(case):
    info = open(os.path.join(case, 'benchCase')).read().split()
    r = dict(zip(info[0::2], info[1::2]))
    r = {'res': int(r['res']), 'ratio': float(r['ratio']), 'dt': float(r['dt']),
         'steps': int(r['steps']), 'box': r['box'], 'd': float(r['d'])}
    r['cells'] = bt.meshCells(case)
    rows = [x for x in blockTables.blockState(case).where(block=0).records()
            if x.time > 0]
    r['steps'] = len(rows)
    t = np.array([x.time for x in rows[:NFIT]])
    vy = np.array([x.vy for x in rows[:NFIT]])
    R = r['ratio']
    a0 = (1 - R)*G/(R + 1)
    r['a'] = np.polyfit(t, vy, 1)[0]/a0
    r['a1'] = vy[0]/t[0]/a0
    r['a5'] = vy[-1]/t[-1]/a0
    r['e'] = (R + 1)*(1/r['a'] - 1)
    r['cpu'] = bt.executionTime(case)
    return r


def key(r):
    return (r['ratio'], r['box'], r['dt'], r['res'])


def split(rs):
    """e = e_f + e_s R by least squares over the runs rs: (e_f, e_s, rms)."""
    R = np.array([r['ratio'] for r in rs])
    e = np.array([r['e'] for r in rs])
    A = np.vstack([np.ones_like(R), R]).T
    c = np.linalg.lstsq(A, e, rcond=None)[0]
    return c[0], c[1], float(np.sqrt(np.mean((A.dot(c) - e)**2)))


def convergence(main_):
    out = []
    for ratio in sorted({r['ratio'] for r in main_}):
        a = {r['res']: r['a'] for r in main_ if r['ratio'] == ratio}
        ns = sorted(a)
        if len(ns) < 2 or ns[-1] != 2*ns[-2]:
            continue
        line = ('rho_s/rho_f = %g: 2 a(d/%d) - a(d/%d) = %.4f'
                % (ratio, ns[-1], ns[-2], 2*a[ns[-1]] - a[ns[-2]]))
        if len(ns) >= 3 and ns[-2] == 2*ns[-3]:
            q = (a[ns[-3]] - a[ns[-2]])/(a[ns[-2]] - a[ns[-1]])
            line += (', observed order %.2f' % math.log2(q) if q > 0
                     else ', no order (the differences change sign)')
        out.append(line)
    return out


def main(work, machine, dt0):
    runs, failed = [], []
    for line in open(os.path.join(work, 'runs')):
        name, rc, wall = line.split()
        if rc != '0':
            failed.append(name)
            continue
        r = readRun(os.path.join(work, name))
        r['wall'] = float(wall)
        runs.append(r)
    runs.sort(key=key)
    dt0 = float(dt0)
    main_ = [r for r in runs if r['box'] == '20' and r['dt'] == dt0]
    base = {(r['ratio'], r['res']): r for r in main_}

    header = ['rho_s/rho_f', 'N = d/h', 'cells', 'deltaT [s]', 'a/a0 (fit 1-5)',
              'a1/a0', 'a5/a0', 'e', 'e N', 'steps', 'CPU s']
    def row(r, extra=()):
        return ([bt.fmt(r['ratio']), r['res'], r['cells'], bt.fmt(r['dt']),
                 '%.4f' % r['a'], '%.4f' % r['a1'], '%.4f' % r['a5'],
                 '%.3f' % r['e'], '%.2f' % (r['e']*r['res']), r['steps'],
                 bt.fmt(r['cpu'])] + list(extra))
    notes = [
        'Machine, date and commit: %s.' % machine,
        'Disk d = 2.5 mm at the centre of a closed 20 d x 20 d box (no-slip '
        'walls), nu = 1e-5 m2/s (d^2/nu = 0.625 s), settings of '
        'tutorials/validation/settlingDisk, fixed deltaT. a0 = (rho_f - '
        'rho_s) g/(rho_s + rho_f) (C_a = 1). a/a0: slope of the least-squares '
        'line through vy at steps 1..5; a1/a0 = vy(t_1)/t_1, a5/a0 = '
        'vy(t_5)/t_5, over a0; e = (R + 1)(a0/a - 1), the extra inertia '
        'implied, in liquid masses of the disk volume. CPU s: the whole run '
        '(ExecutionTime, serial).']
    dtRows = []
    for r in runs:
        b = base.get((r['ratio'], r['res']))
        if r['box'] == '20' and r['dt'] != dt0 and b:
            dtRows.append(row(r, ['%+.4f' % (r['a'] - b['a'])]))
    boxRows = []
    for r in runs:
        b = base.get((r['ratio'], r['res']))
        if r['box'] != '20' and b:
            boxRows.append([r['box'].replace('x', ' x ') + ' d'] + row(r, ['%+.4f' % (r['a'] - b['a'])]))
    with open('addedMass.md', 'w') as f:
        f.write('# Added mass: initial acceleration of a disk released from rest\n\n')
        f.write(bt.table(header, [row(r) for r in main_]))
        for n in notes:
            f.write('\n' + n + '\n')
        ress = sorted({r['res'] for r in main_})
        splits = []
        for n in ress:
            rs = [r for r in main_ if r['res'] == n]
            if len({r['ratio'] for r in rs}) >= 2:
                ef, es, rms = split(rs)
                splits.append('d/%d: e_f = %.3f, e_s = %.4f (rms of the fit '
                              '%.3f)' % (n, ef, es, rms))
        if splits:
            f.write('\nThe extra inertia split as e = e_f + e_s R over the '
                    'ratios (e_f: liquid masses of the disk volume; e_s: a '
                    'fraction of the disk mass): ' + '; '.join(splits) + '.\n')
        conv = convergence(main_)
        if conv:
            f.write('\nFirst-order extrapolation in h: ' + '; '.join(conv) + '.\n')
        if dtRows:
            f.write('\nOther time steps (20 d box); last column a/a0 minus the '
                    'deltaT = %s s value:\n\n' % bt.fmt(dt0))
            f.write(bt.table(header + ['change'], dtRows))
        if boxRows:
            f.write('\nOther boxes (deltaT = %s s, the disk at the centre); last '
                    'column a/a0 minus the 20 d box value:\n\n' % bt.fmt(dt0))
            f.write(bt.table(['box'] + header + ['change'], boxRows))
        if failed:
            f.write('\nFailed runs: %s\n' % ', '.join(failed))
    with open('addedMass.csv', 'w') as f:
        f.write('ratio,N,deltaT,a/a0,steps,cpu_s,box_d,a1/a0,a5/a0,e,cells\n')
        for r in runs:
            f.write('%g,%d,%g,%.6f,%d,%s,%s,%.6f,%.6f,%.6f,%d\n'
                    % (r['ratio'], r['res'], r['dt'], r['a'], r['steps'],
                       '' if r['cpu'] is None else '%g' % r['cpu'], r['box'],
                       r['a1'], r['a5'], r['e'], r['cells']))

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    ax.axhspan(0.97, 1.03, color='tab:green', alpha=0.15,
               label='target 0.97-1.03')
    ax.axhline(1, color='k', lw=0.6)
    for i, ratio in enumerate(sorted({r['ratio'] for r in runs})):
        c = 'C%d' % i
        rs = [r for r in main_ if r['ratio'] == ratio]
        ax.plot([r['res'] for r in rs], [r['a'] for r in rs], 'o-', color=c,
                label='rho_s/rho_f = %g' % ratio)
        other = [r for r in runs if r['ratio'] == ratio and r['box'] == '20'
                 and r['dt'] != dt0]
        for j, dt in enumerate(sorted({r['dt'] for r in other})):
            rs = [r for r in other if r['dt'] == dt]
            ax.plot([r['res'] for r in rs], [r['a'] for r in rs],
                    'sv^D'[j % 4] + '--', color=c, mfc='none', alpha=0.7,
                    ms=7, label='  deltaT = %g s' % dt)
    ax.set_xscale('log', basex=2) if matplotlib.__version__ < '3.3' \
        else ax.set_xscale('log', base=2)
    ress = sorted({r['res'] for r in runs})
    ax.set_xticks(ress)
    ax.set_xticklabels([str(n) for n in ress])
    ax.set_xlabel('N = d/h (cells per diameter)')
    ax.set_ylabel('a/a0 (slope of vy over steps 1-5)')
    ax.set_title('Disk released from rest, 20 d box, deltaT = %g s' % dt0,
                 fontsize=10)
    ax.set_ylim(top=1.08)
    ax.legend(fontsize=6, loc='upper left', ncol=3)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig('addedMass.png', dpi=120)
    print('wrote addedMass.md, addedMass.csv, addedMass.png')


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2], sys.argv[3])
