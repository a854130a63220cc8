# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The soak's measures (see Allrun): soak.py CASE T0 R L [LOG].
The blocks' motion, sum over the blocks of |v|^2 + (omega L)^2 (L: half a
block), as the measure of their kinetic energy (the same blocks
throughout), and the drift of every block from its position at T0, in
units of R. With LOG (a blockSettlingFoam log): the liquid's largest
velocity after T0 below 0.1 % of u_ref = 19.6 cm/s (d = 2.5 mm, density
ratio 2, the pile of hardCases/pile)."""
import math
import re
import sys

import numpy as np

import blockTables

case, t0, r, L = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), \
    float(sys.argv[4])
log = sys.argv[5] if len(sys.argv) > 5 else None
t = blockTables.blockState(case)
a = t.array()
col = {n: t.index(n) for n in ['time', 'block', 'x', 'y', 'vx', 'vy',
                                'omega_z']}
nBlocks = int(a[:, col['block']].max()) + 1
a = a[a[:, col['time']] >= t0 - 1e-9]
# The last row of each (time, block): at a restart time both segments have
# one. Keys ordered by time, then block
tKey = np.round(a[:, col['time']] * 1e9).astype(np.int64)
key = tKey * nBlocks + a[:, col['block']].astype(np.int64)
_, first = np.unique(key[::-1], return_index=True)
a = a[len(key) - 1 - first]
tKey = np.round(a[:, col['time']] * 1e9).astype(np.int64)
uniqueT, ti = np.unique(tKey, return_inverse=True)
times = uniqueT * 1e-9
if len(times) < 2:
    print('FAIL: fewer than two written times from t = %g s' % t0)
    sys.exit(1)
blk = a[:, col['block']].astype(int)
ref = a[ti == 0]
refX = np.zeros(nBlocks)
refY = np.zeros(nBlocks)
refX[ref[:, col['block']].astype(int)] = ref[:, col['x']]
refY[ref[:, col['block']].astype(int)] = ref[:, col['y']]
# speeds as the energy's measure: sum of v^2 (mass-free; the same blocks)
status = 0
drift = float(np.hypot(a[:, col['x']] - refX[blk], a[:, col['y']] - refY[blk]).max())
speed2 = list(np.bincount(ti, weights=a[:, col['vx']]**2 + a[:, col['vy']]**2
                          + (a[:, col['omega_z']] * L)**2))
print('written times %g..%g s (%d); largest drift %.3g r; sum of v^2 at the '
      'start %.3g, largest after %.3g, at the end %.3g (m/s)^2'
      % (times[0], times[-1], len(times), drift / r, speed2[0],
         max(speed2[1:]), speed2[-1]))
if drift > 1e-3 * r:
    print('FAIL: a block moved more than 1e-3 r')
    status = 1
if max(speed2[1:]) > max(speed2[0], 1e-12):
    print('FAIL: the blocks gained energy during the soak')
    status = 1
if log:
    uRef = math.sqrt(math.pi*0.0025/2*(2.0 - 1)*9.81)
    pattern = re.compile(r'max \|U\| in the liquid = (\S+)')
    t, uMax, n = None, 0.0, 0
    with open(log) as f:
        for line in f:
            if line.startswith('Time = '):
                t = float(line.split()[2])
            elif t is not None and t > t0 + 1e-9:
                m = pattern.search(line)
                if m:
                    uMax = max(uMax, float(m.group(1)))
                    n += 1
    print('liquid: largest velocity over %d steps after t = %g s: %.3g m/s = '
          '%.3g %% of u_ref' % (n, t0, uMax, 100*uMax/uRef))
    if n == 0 or not uMax < 1e-3*uRef:
        print('FAIL: liquid velocity above 0.1 %% of u_ref (or none logged)')
        status = 1
if status == 0:
    print('PASS')
sys.exit(status)
