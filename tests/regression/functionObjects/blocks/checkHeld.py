# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Check a staged release on the dry DEM run of check.py's case (clumpDEMFoam
-tableEveryStep), with the flying plate (block 6) given releaseTime 0.02
instead of a velocity.

- Until t = 0.02 the plate is held where it is: x, y, angle exactly the
  initial ones, v = 0 (blockState.dat rows; blockKinematics has its row
  every step).
- After, it falls from rest: y = y0 - g (t - 0.02)^2/2, x and angle fixed.
- depositProfile does not count it while it is held (nAtRest 6, the pile
  only), though a held block has v = 0; at the end it is in flight.

Usage: checkHeld.py <case dir>; exit 0 when all checks pass."""
import os
import sys
import numpy as np

from regressionTools import read_table, check, report
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check as base                     # this folder's check.py  # noqa: E402
one, X0, ANGLE0, PLATE, G = base.one, base.X0, base.ANGLE0, base.PLATE, base.G

T_RELEASE = 0.02


def main(case):
    found = base.tables(case)
    if found is None:
        return report('checks')
    kin, state = found
    tk = kin.where(block=PLATE).col('Time')
    check('plate rows held (t < 0.02, one per step)',
          (tk < T_RELEASE - 1e-9).sum(), 19, 20)
    p = state.where(block=PLATE)
    t = p.col('time')
    held = t < T_RELEASE - 1e-9
    x, y, angle, vx, vy = (p.col(k) for k in ('x', 'y', 'angle', 'vx', 'vy'))
    check('held: max|x - x0| + |y - y0| [m]',
          np.max(abs(x[held] - X0[0]) + abs(y[held] - X0[1])), 0, 0)
    check('held: max|v| [m/s]',
          max(np.max(abs(vx[held])), np.max(abs(vy[held]))), 0, 0)
    fr = ~held
    ye = X0[1] - 0.5 * G * (t[fr] - T_RELEASE)**2
    check('released: max|y - (y0 - g (t - 0.02)^2/2)| [m]',
          np.max(abs(y[fr] - ye)), 0, 1e-6)
    check('released: max|x - x0| [m] (from rest)',
          np.max(abs(x[fr] - X0[0])), 0, 1e-12)
    check('released: max|angle - 30 deg|',
          np.max(abs(angle[fr] - ANGLE0)), 0, 1e-9)
    check('released: last vy [m/s] = -g (0.05 - 0.02)',
          vy[-1], -G * 0.03 * 1.001, -G * 0.03 * 0.999)

    dpath = one(case, 'mound/*/depositProfile.dat')
    if dpath is not None:
        dn, drows, _ = read_table(dpath)
        dcol = {n: i for i, n in enumerate(dn)}
        check('depositProfile rows', len(drows), 10, 10)
        h = drows[:, dcol['Time']] <= T_RELEASE + 1e-9
        check('rows while held', h.sum(), 4, 4)
        check('nAtRest - 6 while held (the held plate, v = 0, not counted)',
              np.max(abs(drows[h, dcol['nAtRest']] - 6)), 0, 0)
        check('nAtRest at t = 0.05 (in flight at 0.29 m/s)',
              drows[-1, dcol['nAtRest']], 6, 6)
    return report('checks')


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
