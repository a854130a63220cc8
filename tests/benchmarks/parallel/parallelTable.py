# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The parallel speed-up table (parallel.md, .csv, .png) from the runs.

Run by parallel/Allrun (bsPython, from its folder)."""
import os, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
import benchTools as bt
case, reps, np_, machine, nB = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], sys.argv[5]
name = sys.argv[6] if len(sys.argv) > 6 else 'parallel'
threeD = name.endswith('3D')
target = 1.8 if threeD else 1.7
cells = bt.meshCells(case)
res = {}
for tag in ('serial', 'np%d' % np_):
    rs = [bt.stepTimes(os.path.join(case, 'log.%s.%d' % (tag, r))) for r in range(1, reps + 1)]
    res[tag] = {k: bt.median([x[k] for x in rs]) for k in ('wall', 'cpu', 'flow', 'coupling', 'DEM')}
    res[tag]['walls'] = [x['wall'] for x in rs]
    res[tag]['steps'] = rs[0]['steps']
s, p = res['serial'], res['np%d' % np_]
speedup = s['wall']/p['wall']
# np_ serial runs at once: the mean over the copies of each repetition
copies = [case] + [case + '.copy%d' % k for k in range(2, np_ + 1)]
together = []
for r in range(1, reps + 1):
    ws = [bt.stepTimes(os.path.join(c, 'log.together.%d' % r))['wall'] for c in copies]
    together.append(sum(ws)/len(ws))
tWall = bt.median(together)
bound = np_*s['wall']/tWall
header = ['run', 'wall s/step (median)', 'wall s/step (runs)', 'CPU s/step (master)',
          'flow', 'coupling', 'DEM', 'speed-up (wall)', 'serial CPU / master CPU']
rows = []
for tag, r in (('serial', s), ('mpirun -np %d' % np_, p)):
    rows.append([tag, bt.fmt(r['wall']), ' '.join(bt.fmt(w) for w in r['walls']),
                 bt.fmt(r['cpu']), bt.fmt(r['flow']), bt.fmt(r['coupling']),
                 bt.fmt(r['DEM']), bt.fmt(s['wall']/r['wall']),
                 bt.fmt(s['cpu']/r['cpu'])])
rows.append(['%d serial runs at once (each)' % np_, bt.fmt(tWall),
             ' '.join(bt.fmt(w) for w in together), '', '', '', '',
             '%s (bound)' % bt.fmt(bound), ''])
notes = ['Machine: ' + machine + '.',
         'Throughput bound: %d serial copies of the case run at once take %s s/step each '
         'against %s alone, so no %d-way run of this case can be faster than %s x '
         'serial on this machine (%d serial runs exchange nothing: what slows them is the '
         'shared memory bandwidth, cache and clock). The parallel run reaches %.0f %% '
         'of that bound.' % (np_, bt.fmt(tWall), bt.fmt(s['wall']), np_, bt.fmt(bound),
                             np_, 100*speedup/bound),
         'Case: %s, %d cells, %s %s, %d fixed steps, '
         '%d interleaved runs each; decomposePar simple (%d 1 1); Open MPI with '
         'mpi_yield_when_idle 1 (a waiting rank gives its core away). Target of issue %s: '
         'speed-up %g (%s). The machine is shared: another process on a core '
         'slows the parallel run more than the serial one (load average at the '
         'end: %s). The last column compares the CPU seconds of the master '
         'rank with the serial ones: a lower bound of the speed-up of one '
         'rank\'s work (its CPU time includes some polling while it waits), '
         'which the wall-clock speed-up approaches on an otherwise idle '
         'machine; it is not a measured wall time.'
         % ('3D lid-driven cube' if threeD else '2D lid-driven box', cells, nB,
            'armour cubes of 8 spheres of 1.2 cm in cells of 5 mm' if threeD
            else 'disks of d/16', s['steps'], reps, np_, '20' if threeD else '7',
            target, 'met' if speedup >= target else 'not met',
            open('/proc/loadavg').read().split()[0])]
bt.writeTable(name + '.md', header, rows,
              '### Parallel speed-up%s (tests/benchmarks/parallel%s)'
              % (', 3D' if threeD else '', ' -3d' if threeD else ''), notes)
open(name + '.csv', 'w').write(
    'run,wall,cpu,flow,coupling,DEM,speedup\n' +
    'serial,%g,%g,%g,%g,%g,1\n' % tuple(s[k] for k in ('wall', 'cpu', 'flow', 'coupling', 'DEM')) +
    'np%d,%g,%g,%g,%g,%g,%g\n' % ((np_,) + tuple(p[k] for k in ('wall', 'cpu', 'flow', 'coupling', 'DEM')) + (speedup,)) +
    'together%d,%g,,,,,%g\n' % (np_, tWall, bound))
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(figsize=(5, 4))
bottom = [0, 0]
for k, col in (('flow', 'C0'), ('coupling', 'C1'), ('DEM', 'C2')):
    v = [s[k], p[k]]
    ax.bar([0, 1], v, bottom=bottom, color=col, label=k + ' (CPU, master)')
    bottom = [b + y for b, y in zip(bottom, v)]
ax.plot([0, 1], [s['wall'], p['wall']], 'ko', label='wall s/step')
ax.plot([1], [s['wall']/target], 'r_', ms=30, label='target (serial / %g)' % target)
ax.plot([1], [s['wall']/bound], 'b_', ms=30,
        label='throughput bound (%d serial at once)' % np_)
ax.set_xticks([0, 1]); ax.set_xticklabels(['serial', '-np %d' % np_])
ax.set_ylabel('s per time step')
ax.set_title('%d cells, %s blocks: speed-up %.2f' % (cells, nB, speedup))
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(name + '.png', dpi=100)
print(open(name + '.md').read())
