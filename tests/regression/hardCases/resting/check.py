# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/resting: spurious currents around the disk resting on the bed
and its height (run from the case folder)."""
import sys

import checks

g, d, ratio, r = 9.81, 0.0025, 2.0, 0.00125
uRef = checks.uRef(d, ratio, g)
uLiq = checks.logSeries()['uLiquid']
late = [u for (tt, u) in uLiq if tt >= 0.15]
yLate = [x.y for x in checks.blockRows() if x.time >= 0.15]
c = checks.Report()
c.ok = bool(late)
uMax = max(late) if late else float('nan')
print('max |U| in the liquid for t >= 0.15 s: %.3g m/s = %.3g %% of u_ref (%.4g m/s)' % (uMax, 100*uMax/uRef, uRef))
print('max |U| in the liquid over the whole run: %.3g m/s' % max(u for (tt, u) in uLiq))
if not uMax < 1e-3*uRef:
    c.fail('spurious velocity %.3g m/s, allowed < %.3g (0.1%% u_ref)' % (uMax, 1e-3*uRef))
if not (min(yLate) >= 0.8*r and max(yLate) <= 1.0*r):
    c.fail('height range [%.4f, %.4f] r, allowed [0.8, 1.0] r' % (min(yLate)/r, max(yLate)/r))
sys.exit(c.done())
