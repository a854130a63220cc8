# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/nearlyNeutral: initial acceleration, fall velocity and drift
of the disk of density ratio 1.01 (run from the case folder)."""
import sys

import checks

rows = checks.blockRows()
g, d, ratio = 9.81, 0.0025, 1.01
uRef = checks.uRef(d, ratio, g)
a0 = g*(ratio - 1)/(ratio + 1)
aNum = -rows[4].vy/rows[4].time
vEnd = rows[-1].vy
drift = max(abs(r.x - 0.01) for r in rows)
c = checks.Report()
checks.initialAcceleration(c, aNum, a0, 0.7886)
print('fall velocity at t = %.3g s: %.5g m/s = %.4f u_ref' % (rows[-1].time, -vEnd, -vEnd/uRef))
if not (0.18 <= -vEnd/uRef <= 0.35):
    c.fail('fall velocity %.4f u_ref, allowed [0.18, 0.35]' % (-vEnd/uRef))
if drift > 1e-3*d:
    c.fail('lateral drift %.3g m, allowed < %.3g' % (drift, 1e-3*d))
sys.exit(c.done())
