# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The serial and the parallel run's block 0 compared (in the tutorial's
folder): prints the largest differences of position (in cell sizes) and
velocity (of the largest speed) and of the final fall velocity; exit 1 when
the final velocities differ by more than 0.1 %.

Usage: compare.py serialCase parallelCase h"""
import os
import sys
import numpy as np

try:
    import blockTables
except ImportError:     # run without the project's bsPython (etc/RunFunctions)
    sys.path.insert(0, os.path.join(os.environ.get('BLOCKSETTLING_PROJECT', ''),
                                    'tools'))
    import blockTables

h = float(sys.argv[3])
a, b = (blockTables.blockState(case).where(block=0) for case in sys.argv[1:3])
m = min(len(a), len(b))
ta, tb = a['time'][m-1], b['time'][m-1]
if abs(ta - tb) > 1e-9*max(1.0, ta):
    print('FAIL: the two runs took different time steps (t %g vs %g)' % (ta, tb))
    sys.exit(1)
pa, pb = (np.stack([r['x'][:m], r['y'][:m]], axis=1) for r in (a, b))
va, vb = (np.stack([r['vx'][:m], r['vy'][:m]], axis=1) for r in (a, b))
dpos = np.abs(pa - pb).max()/h
vmax = np.abs(va).max()
dvel = np.abs(va - vb).max()/vmax
vEnd = (va[m-1, 1], vb[m-1, 1])
rel = abs(vEnd[0] - vEnd[1])/abs(vEnd[0])
print('steps              %d' % m)
print('maxPositionDiff    %.3e   # cell sizes' % dpos)
print('maxVelocityDiff    %.3e   # of the largest speed' % dvel)
print('finalFallVelocity  %.8g %.8g' % vEnd)
print('finalVelocityDiff  %.3e' % rel)
print('ok                 %d' % (rel <= 1e-3))
sys.exit(0 if rel <= 1e-3 else 1)
