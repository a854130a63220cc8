# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/light: the light disk's initial acceleration, rise and drift
(run from the case folder)."""
import sys

import checks

rows = checks.blockRows()
g, d, ratio = 9.81, 0.0025, 0.5
a0 = g*(1 - ratio)/(ratio + 1)
aNum = rows[4].vy/rows[4].time
rise = rows[-1].y - 0.02
vmin = min(r.vy for r in rows)
drift = max(abs(r.x - 0.01) for r in rows)
c = checks.Report()
checks.initialAcceleration(c, aNum, a0, 0.7360, ' (upward)')
print('rise at t = %.3g s: %.4g m = %.3g d, smallest vertical velocity %.3g m/s' % (rows[-1].time, rise, rise/d, vmin))
if not (rise > 2*d and vmin > 0):
    c.fail('rise %.3g d (allowed > 2), smallest v %.3g (allowed > 0)' % (rise/d, vmin))
if drift > 5e-2*d:
    c.fail('lateral drift %.3g m, allowed < %.3g' % (drift, 5e-2*d))
sys.exit(c.done())
