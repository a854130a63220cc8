# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/pileContacts: the parallel run and the restarts against the
serial run (see Allrun). Run in the serial case's folder."""
import filecmp
import math
import os
import sys

import numpy as np

import blockTables

R = 0.000625                 # element radius [m]
G = 9.81
COLS = ['x', 'y', 'vx', 'vy', 'omega_z']


def table(case, start):
    t = blockTables.read(os.path.join(case, 'postProcessing', 'blocks',
                                      start, 'blockState.dat'))
    return t.array()[:, [t.index(c) for c in ['time', 'block'] + COLS]]


def last(a):
    return a[a[:, 0] == a[-1, 0]]


def at(a, t):
    """The rows of the sample nearest to time t."""
    times = np.unique(a[:, 0])
    return a[a[:, 0] == times[np.argmin(np.abs(times - t))]]


def apart(s, p):
    return float(np.max(np.hypot(s[:, 2] - p[:, 2], s[:, 3] - p[:, 3]))) / R


status = 0
serial = table('.', '0')
par = table('../parallel', '0')
s, p = last(serial), last(par)
if s.shape != p.shape or s[0, 0] != p[0, 0]:
    print('FAIL: parallel: ends at t = %g with %d rows, serial at %g with %d'
          % (p[0, 0], len(p), s[0, 0], len(s)))
    sys.exit(1)
dx = apart(s, p)
dx0 = apart(at(serial, 0.05), at(par, 0.05))
dv = np.max(np.hypot(s[:, 4] - p[:, 4], s[:, 5] - p[:, 5])) / math.sqrt(G * R)
falling = s[-1]
print('serial end t = %g: falling block at (%.4g, %.4g) mm, v %.3g m/s'
      % (s[0, 0], 1e3 * falling[2], 1e3 * falling[3], falling[5]))
print('parallel against serial: at t = 0.05 s max |dx| %.3g r; at t = %g '
      'max |dx| %.3g r, max |dv| %.3g sqrt(g r)' % (dx0, s[0, 0], dx, dv))
if not (dx0 < 1e-4 and dx < 1e-3 and dv < 5e-4):
    print('FAIL: parallel differs from serial by more than allowed (1e-4 r '
          'at 0.05 s, 1e-3 r and 5e-4 sqrt(g r) at the end)')
    status = 1
if falling[3] > 0.0125:
    print('FAIL: the dropped block did not land on the pile (y = %.4g mm)'
          % (1e3 * falling[3]))
    status = 1

end = '%g' % s[0, 0]
for t0 in ('0.1',):
    d = '../restart' + t0
    same = filecmp.cmp(os.path.join(end, 'uniform', 'blockState'),
                       os.path.join(d, end, 'uniform', 'blockState'),
                       shallow=False)
    r = table(d, t0)
    ref = serial[serial[:, 0] > float(t0) + 1e-12]
    rr = r[r[:, 0] > float(t0) + 1e-12]
    rows = len(ref) == len(rr)
    diff = float(np.max(np.abs(ref - rr))) if rows else float('nan')
    print('restart from %s s: %s/uniform/blockState %s; table %d rows, max '
          'difference %.3g' % (t0, end, 'identical' if same else 'DIFFERS',
                               len(rr), diff))
    if not same or not rows or diff != 0:
        print('FAIL: the restart from %s s does not continue the run '
              'exactly' % t0)
        status = 1

if status == 0:
    print('PASS')
sys.exit(status)
