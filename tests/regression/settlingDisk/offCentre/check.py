# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""settlingDisk/offCentre: the off-centre disk's migration to the
centreline (run from the case folder)."""
import sys

import checks

d, xc = 0.0025, 0.01
off = d/2
rows = checks.blockRows()
fall = [r for r in rows if r.y > 0.004] or rows
rel = [(r.x - xc)/off for r in fall]
c = checks.Report()
print('offset / release offset: max %.4f, min %.4f, at the end (t = %.3g s, y = %.4g m) %.4f'
      % (max(rel), min(rel), fall[-1].time, fall[-1].y, rel[-1]))
if not abs(rel[-1]) < 0.6:
    c.fail('offset at the end %.4f of the release offset, allowed below 0.6' % rel[-1])
if min(rel) < -0.1:
    c.fail('crossed the centreline by %.4f of the offset, allowed 0.1' % -min(rel))
if max(rel) > 1.02:
    c.fail('moved away from the centreline to %.4f of the offset, allowed 1.02' % max(rel))
sys.exit(c.done())
