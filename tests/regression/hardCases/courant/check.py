# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/courant: step control, fall velocity and continuity of the
settling disk at Courant number 0.9 (run from the case folder)."""
import sys

import checks

uRef = checks.uRef(0.0025, 1.25, 9.81)
log = checks.logSeries()
co, cont = log['courant'], log['continuity']
rows = checks.blockRows()
vEnd = -rows[-1].vy/uRef
vMin = min(-x.vy for x in rows if x.time >= 0.05)/uRef
coMax = max(c for _, c in co)
coLate = max(c for tt, c in co if tt >= 0.2)
c = checks.Report()
print('%d steps to t = %.4g s; Courant number max %.4g (second half %.4g)' % (len(co), rows[-1].time, coMax, coLate))
print('fall velocity at the end %.4f u_ref (default limits: 0.606), smallest after t = 0.05 s %.4f; continuity max %.3g'
      % (vEnd, vMin, max(cont)))
if not rows[-1].time >= 0.4 - 1e-9:
    c.fail('the run stopped at t = %.4g s' % rows[-1].time)
if not coMax < 1.05:
    c.fail('Courant number %.4g, allowed < 1.05' % coMax)
if not coLate >= 0.8:
    c.fail('Courant number %.4g in the second half, expected >= 0.8 (the limit inactive?)' % coLate)
if not (vMin > 0 and 0.2 <= vEnd <= 0.7):
    c.fail('fall velocity %.4f u_ref at the end (allowed [0.2, 0.7]), smallest %.4f (allowed > 0)' % (vEnd, vMin))
if not max(cont) < 1e-6:
    c.fail('continuity error %.3g after the rigid correction, allowed < 1e-6' % max(cont))
sys.exit(c.done())
