#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Table and plot of the settling-disk speed/error sweep (settlingDiskSweep).

Usage: sweepTable.py WORK "machine line"

Reads WORK/runs (lines: variant resolution wallSeconds exitCode) and each
case WORK/<variant>_<res> (log.blockMesh, log.blockSettlingFoam,
terminalVelocity written by the tutorial's terminalVelocity.py); writes
sweep.md, sweep.csv and sweep.png in the current folder.

Observed order of convergence, per variant:
  - fit: least-squares slope of log|error| against log(h) over the runs
    (error against the digitised reference, itself uncertain by ~1%);
  - reference-free, from the three finest resolutions n1 < n2 < n3 with
    v_n = v + C n^-p:  (v_n1 - v_n2)/(v_n2 - v_n3)
                       = (n1^-p - n2^-p)/(n2^-p - n3^-p), solved for p
    (for n, 2n, 4n: p = ln(|v_n - v_2n| / |v_2n - v_4n|) / ln 2); not
    defined when the differences change sign (oscillating convergence).
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'common'))
import benchTools as bt


def readRun(case):
    r = {'cells': None, 'steps': 0, 'cpu': None, 'flow': None,
         'coupling': None, 'DEM': None, 'vt': None, 'err': None}
    if os.path.exists(os.path.join(case, 'log.blockMesh')):
        r['cells'] = bt.meshCells(case)
    reTot = re.compile(r'totals: flow = ([0-9.eE+-]+) s, coupling = '
                       r'([0-9.eE+-]+) s, DEM = ([0-9.eE+-]+) s')
    log = os.path.join(case, 'log.blockSettlingFoam')
    if os.path.exists(log):
        with open(log) as f:
            for line in f:
                if line.startswith('Time = '):
                    r['steps'] += 1
                elif line.startswith('ExecutionTime = '):
                    r['cpu'] = float(line.split()[2])
                else:
                    m = reTot.search(line)
                    if m:
                        r['flow'], r['coupling'], r['DEM'] = map(float, m.groups())
    tv = os.path.join(case, 'terminalVelocity')
    if os.path.exists(tv):
        w = open(tv).read().split()
        r['vt'], r['err'] = float(w[0]), float(w[2])
    return r


def order(rows):
    """(fitted slope, [(n, p)] reference-free) for rows of one variant."""
    ok = [x for x in rows if x['err'] is not None and x['err'] != 0]
    fit = None
    if len(ok) >= 2:
        X = [math.log(1.0/x['res']) for x in ok]
        Y = [math.log(abs(x['err'])) for x in ok]
        mx, my = sum(X)/len(X), sum(Y)/len(Y)
        sxx = sum((a - mx)**2 for a in X)
        fit = sum((a - mx)*(b - my) for a, b in zip(X, Y))/sxx
    byRes = {x['res']: x['vt'] for x in rows if x['vt'] is not None}
    trip = []
    if len(byRes) >= 3:
        n1, n2, n3 = sorted(byRes)[-3:]
        d12, d23 = byRes[n1] - byRes[n2], byRes[n2] - byRes[n3]
        if d12*d23 > 0:
            q = d12/d23

            def f(p):
                return (n1**-p - n2**-p)/(n2**-p - n3**-p) - q
            lo, hi = 0.05, 8.0
            if f(lo)*f(hi) < 0:
                for _ in range(100):
                    mid = 0.5*(lo + hi)
                    if f(lo)*f(mid) <= 0:
                        hi = mid
                    else:
                        lo = mid
                trip.append(((n1, n2, n3), 0.5*(lo + hi)))
            else:
                trip.append(((n1, n2, n3), None))
        else:
            trip.append(((n1, n2, n3), None))
    return fit, trip


def main(work, machine):
    rows = []
    with open(os.path.join(work, 'runs')) as f:
        for line in f:
            v, res, wall, rc = line.split()
            r = readRun(os.path.join(work, '%s_%s' % (v, res)))
            r.update(variant=v, res=int(res), wall=float(wall), rc=int(rc))
            rows.append(r)

    header = ['settings', 'd/h', 'cells', 'steps', 'wall s', 'solver CPU s',
              'CPU us/(cell step)', 'flow : coupling : DEM', 'v_t/u_ref',
              'error %']
    table, csv = [], ['settings,res,cells,steps,wall,cpu,usPerCellStep,flow,'
                      'coupling,DEM,vtOverUref,error']
    for r in rows:
        us = (1e6*r['cpu']/(r['cells']*r['steps'])
              if r['cpu'] and r['steps'] and r['cells'] else None)
        tot = (r['flow'] or 0) + (r['coupling'] or 0) + (r['DEM'] or 0)
        split = ('%.0f : %.0f : %.0f %%' % tuple(100*r[k]/tot for k in
                 ('flow', 'coupling', 'DEM')) if tot > 0 else '-')
        err = ('%+.2f' % (100*r['err']) if r['err'] is not None else
               'stopped (killed)' if r['rc'] in (130, 137, 143) else
               'failed (exit %d)' % r['rc'] if r['rc'] else 'no window')
        table.append([r['variant'], r['res'], r['cells'], r['steps'],
                      '%.1f' % r['wall'], bt.fmt(r['cpu']), bt.fmt(us),
                      split, bt.fmt(r['vt'], 4), err])
        csv.append(','.join(str(x) for x in (
            r['variant'], r['res'], r['cells'], r['steps'], r['wall'],
            r['cpu'], us, r['flow'], r['coupling'], r['DEM'], r['vt'],
            r['err'])))

    variants = []
    for r in rows:
        if r['variant'] not in variants:
            variants.append(r['variant'])
    notes = ['Machine: ' + machine + '.',
             'Reference: 0.570 u_ref = 5.59 cm/s (Koblitz et al. 2017, '
             'digitised, uncertain by ~1%); v_t = mean fall velocity over '
             't/t_ref = 20..25. Wall time: the whole tutorial Allrun (mesh, '
             'solver, post-processing) on a shared 2-core machine; CPU: the '
             'solver\'s ExecutionTime; split: the solver\'s CPU totals.']
    for v in variants:
        fit, trip = order([r for r in rows if r['variant'] == v])
        s = 'Observed order, %s: ' % v
        s += ('fit of |error| against h: %.2f' % fit) if fit is not None \
            else 'fit: too few runs with a terminal velocity'
        for n, p in trip:
            s += '; reference-free from d/%d, d/%d, d/%d: %s' % (
                n + ('%.2f' % p if p is not None else
                     'not defined (not monotone or outside 0.05..8)',))
        notes.append(s + '.')
    bt.writeTable('sweep.md', header, table,
                  '### Settling disk: speed against error '
                  '(tests/benchmarks/settlingDiskSweep)', notes)
    with open('sweep.csv', 'w') as f:
        f.write('\n'.join(csv) + '\n')

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    for i, v in enumerate(variants):
        rs = [r for r in rows if r['variant'] == v and r['err'] is not None]
        if not rs:
            continue
        col = 'C%d' % i
        a1.loglog([r['wall'] for r in rs], [100*abs(r['err']) for r in rs],
                  'o-', color=col, label=v)
        for r in rs:
            a1.annotate('d/%d%s' % (r['res'], '' if r['err'] > 0 else ' (-)'),
                        (r['wall'], 100*abs(r['err'])), fontsize=7,
                        textcoords='offset points', xytext=(3, 3))
        a2.loglog([r['res'] for r in rs], [100*abs(r['err']) for r in rs],
                  'o-', color=col, label=v)
    a1.axhline(1, color='0.6', ls=':', label='reference uncertainty ~1%')
    a1.set_xlabel('wall-clock time of the run [s]')
    a1.set_ylabel('|terminal-velocity error| [%]')
    a1.legend(fontsize=8)
    base = [r for r in rows if r['variant'] == variants[0] and r['err']]
    if len(base) >= 2:
        n0, e0 = base[0]['res'], 100*abs(base[0]['err'])
        ns = [r['res'] for r in base]
        a2.loglog(ns, [e0*n0/n for n in ns], 'k--', lw=0.8, label='first order')
    a2.axhline(1, color='0.6', ls=':')
    a2.set_xlabel('cells per diameter d/h')
    a2.set_ylabel('|terminal-velocity error| [%]')
    a2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig('sweep.png', dpi=100)
    print(open('sweep.md').read())


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2])
