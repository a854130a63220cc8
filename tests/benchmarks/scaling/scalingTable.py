# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The scaling table (scaling.md, .csv, .png) from the runs in work.

Run by scaling/Allrun (bsPython, from its folder)."""
import glob, os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
import benchTools as bt
import numpy as np
work, reps, machine = sys.argv[1], int(sys.argv[2]), sys.argv[3]
rows = []
for line in open(os.path.join(work, 'cases')):
    name, series, L, res, n = line.split()
    case = os.path.join(work, name)
    logs = sorted(glob.glob(os.path.join(case, 'log.[0-9]*')))
    rs = [bt.stepTimes(l) for l in logs]
    r = dict(name=name, series=series, L=float(L), res=int(res), blocks=int(n),
             cells=bt.meshCells(case), covered=bt.coveredCells(case))
    for k in ('cpu', 'flow', 'coupling', 'DEM'):
        r[k] = bt.median([x[k] for x in rs])
    rows.append(r)

def fit(cols):
    A = np.array([[r[c] if isinstance(c, str) else c(r) for c in cols] for r in rows], float)
    y = np.array([r['coupling'] for r in rows])
    # relative misfit: the times span two decades
    coef, *_ = np.linalg.lstsq(A/y[:, None], np.ones_like(y), rcond=None)
    pred = A @ coef
    rms = float(np.sqrt(np.mean(((pred - y)/y)**2)))
    return coef, pred, rms

cA, pA, eA = fit(['cells', 'covered'])
cB, pB, eB = fit(['cells', lambda r: r['cells']*max(r['blocks'], 1)])
header = ['series', 'box side cm', 'd/h', 'blocks', 'cells', 'covered cells',
          'CPU s/step', 'flow s/step', 'coupling s/step', 'DEM s/step',
          'coupling fit a cells + b covered', 'coupling fit a cells + c cells blocks']
table, csv = [], ['name,series,L,res,blocks,cells,covered,cpu,flow,coupling,DEM']
for i, r in enumerate(rows):
    table.append([r['series'], '%g' % (100*r['L']), r['res'],
                  r['blocks'],
                  r['cells'], r['covered'], bt.fmt(r['cpu']), bt.fmt(r['flow']),
                  bt.fmt(r['coupling']), bt.fmt(r['DEM']), bt.fmt(pA[i]),
                  bt.fmt(pB[i])])
    csv.append(','.join(str(r[k]) for k in ('name', 'series', 'L', 'res', 'blocks',
               'cells', 'covered', 'cpu', 'flow', 'coupling', 'DEM')))
notes = [
    'Machine: ' + machine + '.',
    'Median of %d interleaved runs of %d steps each (common/makeBoxCase lid-'
    'driven box, fixed deltaT; the blocks series: the runs of its folder, '
    'see the reproduce line); coupling = the solver\'s coupling CPU time '
    '(forces, solid fraction, rigid overwrite, pcorr re-projection, checks).'
    % (reps, bt.stepTimes(os.path.join(work, rows[0]['name'], 'log.1'))['steps']),
    'Fit coupling = a cells + b coveredCells: a = %.3g us per cell, b = %.3g us '
    'per covered cell, rms relative misfit %.0f %%.' % (1e6*cA[0], 1e6*cA[1], 100*eA),
    'Fit coupling = a cells + c cells blocks: a = %.3g us per cell, c = %.3g us '
    'per cell and block, rms relative misfit %.0f %%.' % (1e6*cB[0], 1e6*cB[1], 100*eB),
]

nMost = max(set(r['cells'] for r in rows), key=lambda n: sum(r['cells'] == n for r in rows))
sm = [r for r in rows if r['cells'] == nMost and r['blocks'] > 0]
if len(sm) >= 2:
    sl, ic = np.polyfit([r['covered'] for r in sm], [r['coupling'] for r in sm], 1)
    notes.append('The %d cases of %d cells with disks: coupling = %.3g s + %.3g us '
                 'per covered cell (least squares); without disks: %s s.'
                 % (len(sm), nMost, ic, 1e6*sl,
                    ', '.join(bt.fmt(r['coupling']) for r in rows
                              if r['cells'] == nMost and r['blocks'] == 0) or '-'))
bt.writeTable('scaling.md', header, table,
              '### Scaling (tests/benchmarks/scaling)', notes)
open('scaling.csv', 'w').write('\n'.join(csv) + '\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
for s, col in (('mesh', 'C0'), ('refine', 'C1'), ('blocks', 'C2')):
    rs = [r for r in rows if s in r['series'].split(',')]
    rs.sort(key=lambda r: (r['cells'], r['covered']))
    a1.loglog([r['cells'] for r in rs], [r['cpu'] for r in rs], 'o-', color=col,
              label='%s: total' % s)
    a1.loglog([r['cells'] for r in rs], [r['coupling'] for r in rs], 's--',
              color=col, label='%s: coupling' % s)
# the cases on the most common mesh: coupling against covered cells
same = sorted((r for r in rows if r['cells'] == nMost), key=lambda r: r['covered'])
x = np.linspace(0, max(r['covered'] for r in same), 10)
for r in same:
    a2.plot(r['covered'], 1e3*r['coupling'], 'o',
            color={'mesh': 'C0', 'refine': 'C1'}.get(r['series'].split(',')[0], 'C2'))
    a2.annotate(r['name'], (r['covered'], 1e3*r['coupling']), fontsize=6,
                textcoords='offset points', xytext=(3, -8))
if len(sm) >= 2:
    a2.plot(x, 1e3*(ic + sl*x), 'k--', lw=0.8,
            label='%.3g ms + %.3g us per covered cell' % (1e3*ic, 1e6*sl))
a1.set_xlabel('cells'); a1.set_ylabel('CPU s per step'); a1.legend(fontsize=7)
a2.set_xlabel('covered cells (cases of %d cells)' % nMost)
a2.set_ylabel('coupling CPU [ms per step]')
a2.legend(fontsize=7)
fig.tight_layout()
fig.savefig('scaling.png', dpi=100)
print(open('scaling.md').read())
