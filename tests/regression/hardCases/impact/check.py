# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/impact: the heavy disk's approach to the wall and its end state
(run from the case folder)."""
import sys

import checks

rows = checks.blockRows()
r = 0.00125
yMin = min(x.y for x in rows)
vImpact = max(-x.vy for x in rows)
yEnd, vEnd = rows[-1].y, (rows[-1].vx**2 + rows[-1].vy**2)**0.5
c = checks.Report()
print('impact speed %.4g m/s, closest approach %.4f r, end: y = %.4f r, |v| = %.3g m/s' % (vImpact, yMin/r, yEnd/r, vEnd))
if yMin < 0.8*r:
    c.fail('closest approach %.4f r, allowed >= 0.8 r (tunnelling)' % (yMin/r))
if not (0.8*r <= yEnd <= 1.05*r):
    c.fail('final height %.4f r, allowed [0.8, 1.05] r' % (yEnd/r))
if vEnd > 0.01*vImpact:
    c.fail('final speed %.3g m/s, allowed < %.3g (1%% of impact)' % (vEnd, 0.01*vImpact))
sys.exit(c.done())
