# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The same units in two runs of a case (serial and decomposed): the largest
difference of the units' centres at every table time up to T, over the
element radius r, against the allowed tol.

    compareRuns.py caseA caseB T r tol

Prints one line per written time and a PASS/FAIL line; exit 1 on FAIL."""
import sys

import numpy as np

import blockTables

a_case, b_case, T, r, tol = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
A, B = blockTables.blockState(a_case), blockTables.blockState(b_case)
a, b = A.array(), B.array()
ci = {n: i for i, n in enumerate(A.names)}
xyz = [ci['x'], ci['y'], ci['z']]
worst = 0.0
for t in np.unique(a[:, ci['time']]):
    if t > T + 1e-9:
        break
    ra = a[a[:, ci['time']] == t]
    rb = b[np.isclose(b[:, ci['time']], t, rtol=0, atol=1e-9)]
    if len(ra) != len(rb):
        print('FAIL t = %g: %d rows in %s, %d in %s' % (t, len(ra), a_case, len(rb), b_case))
        sys.exit(1)
    d = np.abs(ra[:, xyz] - rb[:, xyz]).max()/r
    worst = max(worst, d)
    if abs(t/0.2 - round(t/0.2)) < 1e-6:
        print('t = %.2f: max |x_serial - x_parallel| / r = %.3g' % (t, d))
ok = worst <= tol
print('%s serial against -np 2 up to t = %g: max |dx| / r = %.3g (allowed 0 .. %g)'
      % ('PASS' if ok else 'FAIL', T, worst, tol))
sys.exit(0 if ok else 1)
