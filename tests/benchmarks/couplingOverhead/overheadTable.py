# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The coupling overhead table (NAME.md, .csv, .png: overhead, or overhead3D for
the 3D form) from the runs in work.

Run by couplingOverhead/Allrun (bsPython, from its folder)."""
import sys, os
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
import benchTools as bt
work, reps, steps, machine = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
pcorrTol = sys.argv[5]
outName = sys.argv[6]
threeD = outName.endswith('3D')
blocks = []
for a in sys.argv[7:]:
    case, n, label = a.split(':')
    blocks.append((case, int(n), label.replace(',', ' of ')))
if pcorrTol:
    n = [b for b in blocks if ' of ' not in b[2]][-1][1]
    blocks.append(('blocks%d_pcorr' % n, n, '%d, pcorr tolerance %s' % (n, pcorrTol)))

def runs(case):
    return [bt.stepTimes(os.path.join(work, case, 'log.%d' % r))
            for r in range(1, reps + 1)]

def med(rs, k):
    return bt.median([r[k] for r in rs])

piso = runs('pisoFoam')
pCpu, pWall = med(piso, 'cpu'), med(piso, 'wall')
cells = bt.meshCells(os.path.join(work, 'pisoFoam'))
rows = [['pisoFoam', '-', '-', bt.fmt(pCpu), '1', '-', '-', '-', bt.fmt(pWall),
         bt.fmt(pWall/pWall)]]
csv = ['case,blocks,coveredCells,cpuPerStep,ratio,flow,coupling,DEM,wallPerStep,wallRatio']
csv.append('pisoFoam,,,%g,1,,,,%g,1' % (pCpu, pWall))
plot = []
ratios = {}
for case, n, label in blocks:
    rs = runs(case)
    cov = bt.coveredCells(os.path.join(work, case))
    c, w = med(rs, 'cpu'), med(rs, 'wall')
    fl, co, de = med(rs, 'flow'), med(rs, 'coupling'), med(rs, 'DEM')
    rows.append(['blockSettlingFoam', label, cov, bt.fmt(c), bt.fmt(c/pCpu),
                 bt.fmt(fl), bt.fmt(co), bt.fmt(de), bt.fmt(w), bt.fmt(w/pWall)])
    csv.append('blockSettlingFoam,%s,%d,%g,%g,%g,%g,%g,%g,%g'
               % (label, cov, c, c/pCpu, fl, co, de, w, w/pWall))
    plot.append((label, fl, co, de, c))
    ratios[label] = c/pCpu

notes = [
    'Machine: ' + machine + '.',
    'Case: %s, %s cells, %d fixed time steps, median of %d '
    'interleaved runs; CPU s/step from ExecutionTime over the steps after the '
    'first 3 (the last, which writes, left out); flow / coupling / DEM from '
    'the solver\'s CPU time lines (0.01 s clock: the split is approximate and '
    'need not add up to the total, which also has the time-step control and '
    'output). "0": an empty block system (blocks ();).'
    % ('3D lid-driven cube, armour cubes of 8 spheres of 1.2 cm in cells of '
       '5 mm' if threeD else '2D lid-driven box', cells, steps, reps),
]
targets = []
limits = (('0', 1.05), ('100', 1.2)) if threeD else (('0', 1.1), ('100', 1.3))
for label, limit in limits:
    if label in ratios:
        targets.append('%s blocks: %.2f x pisoFoam against the target %g x (%s)'
                       % (label, ratios[label], limit,
                          'met' if ratios[label] <= limit else 'not met'))
if threeD:
    notes.append('Targets of issue 20 (CPU time ratio, 3D, at least 500,000 '
                 'cells): ' + '; '.join(targets) + '.')
else:
    notes.append('Targets of issue 7 (CPU time ratio; the 1.3 x target is for 100 '
                 'blocks at d/16): ' + '; '.join(targets) + '.')
header = ['solver', 'blocks', 'covered cells', 'CPU s/step', 'ratio to pisoFoam',
          'flow s/step', 'coupling s/step', 'DEM s/step', 'wall s/step',
          'wall ratio']
bt.writeTable(outName + '.md', header, rows,
              '### Coupling overhead%s (tests/benchmarks/couplingOverhead%s)'
              % (', 3D' if threeD else '', ' -3d' if threeD else ''), notes)
with open(outName + '.csv', 'w') as f:
    f.write('\n'.join(csv) + '\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(6, 4))
x = range(len(plot))
bottom = [0]*len(plot)
for i, (name, col) in enumerate((('flow', 'C0'), ('coupling', 'C1'), ('DEM', 'C2'))):
    v = [p[1 + i] for p in plot]
    ax.bar(x, v, bottom=bottom, color=col, label=name)
    bottom = [b + y for b, y in zip(bottom, v)]
ax.plot(x, [p[4] for p in plot], 'ko', label='total (ExecutionTime)')
ax.axhline(pCpu, color='k', ls='--', label='pisoFoam')
ax.axhline(limits[0][1]*pCpu, color='0.5', ls=':',
           label='%g x, %g x pisoFoam' % (limits[0][1], limits[1][1]))
ax.axhline(limits[1][1]*pCpu, color='0.5', ls=':')
ax.set_xticks(list(x))
ax.set_xticklabels([p[0].replace(', pcorr tolerance ', '\npcorr ') for p in plot], fontsize=8)
ax.set_xlabel('armour cubes of 8 spheres' if threeD
              else 'blocks (disks of d/16 unless said)')
ax.set_ylabel('CPU s per time step')
ax.set_title('blockSettlingFoam vs pisoFoam, %d cells' % cells)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(outName + '.png', dpi=100)
print(open(outName + '.md').read())
