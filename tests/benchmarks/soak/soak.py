# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The soak's measures (see Allrun): soak.py CASE T0 R.
The blocks' motion, sum over the blocks of |v|^2 + (omega L)^2 with
L = 0.02 m (half a plate), as the measure of their kinetic energy (the
same blocks throughout), and the drift of every block from its position
at T0, in units of R."""
import sys

import numpy as np

import blockTables

case, t0, r = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
t = blockTables.blockState(case)
a = t.array()
col = {n: t.index(n) for n in ['time', 'block', 'x', 'y', 'vx', 'vy',
                                'omega_z']}
times = np.unique(a[:, col['time']])
times = times[times >= t0 - 1e-9]
if len(times) < 2:
    print('FAIL: fewer than two written times from t = %g s' % t0)
    sys.exit(1)


nBlocks = int(a[:, col['block']].max()) + 1


def at(time):
    """The blocks at a written time (the last row of each block: at a
    restart time both segments have one)."""
    return a[np.abs(a[:, col['time']] - time) < 1e-9][-nBlocks:]


ref = at(times[0])
# speeds as the energy's measure: sum of v^2 (mass-free; the same blocks)
status = 0
drift = 0.0
speed2 = []
for time in times:
    s = at(time)
    d = np.hypot(s[:, col['x']] - ref[:, col['x']],
                 s[:, col['y']] - ref[:, col['y']])
    drift = max(drift, float(d.max()))
    speed2.append(float(np.sum(s[:, col['vx']]**2 + s[:, col['vy']]**2
                               + (s[:, col['omega_z']] * 0.02)**2)))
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
if status == 0:
    print('PASS')
sys.exit(status)
