# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""settlingDisk/parallel: the serial and the parallel run's disk at the end
(argument: the work folder with serial/ and parallel/)."""
import sys

import checks

w = sys.argv[1]
s = checks.blockRows(w + '/serial')[-1]
p = checks.blockRows(w + '/parallel')[-1]
dv = abs(p.vy - s.vy)/abs(s.vy)
print('serial:   t = %.6g s, y = %.8g m, v = %.8g m/s' % (s.time, s.y, s.vy))
print('parallel: t = %.6g s, y = %.8g m, v = %.8g m/s' % (p.time, p.y, p.vy))
print('relative difference of the fall velocity %.3g' % dv)
c = checks.Report()
if not (abs(p.time - s.time) < 1e-9 and dv < 1e-3 and abs(p.y - s.y) < 1e-3*abs(0.04 - s.y)):
    c.fail('velocity difference %.3g (allowed < 1e-3), height difference %.3g m' % (dv, abs(p.y - s.y)))
sys.exit(c.done())
