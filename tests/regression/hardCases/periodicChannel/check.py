# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/periodicChannel: the scene on the periodic plane against the
same scene in the middle (see Allrun): check.py PLANE MIDDLE; or the same
scene serial and parallel: check.py -same SERIAL PARALLEL."""
import math
import sys

import checks

W, d = 0.02, 0.0025
same = sys.argv[1] == '-same'
if same:
    sys.argv.pop(1)
plane, middle = sys.argv[1], sys.argv[2]
shift = 0.0 if same else W/2
a = checks.blockRows(plane)
b = checks.blockRows(middle)
c = checks.Report()
uRef = checks.uRef(d, 2.0)
key = lambda r: (round(r.time, 9), int(r.block))
bIndex = {key(r): r for r in b}
worstX = worstV = 0.0
n = 0
for r in a:
    s = bIndex.get(key(r))
    if s is None:
        continue
    n += 1
    dx = (r.x - (s.x - shift) + W/2) % W - W/2
    worstX = max(worstX, math.hypot(dx, r.y - s.y))
    worstV = max(worstV, math.hypot(r.vx - s.vx, r.vy - s.vy))
    if not (0 <= r.x < W):
        c.fail('disk %d at x = %g outside [0, W) at t = %g' % (r.block, r.x, r.time))
tEnd = max(r.time for r in a)
start = {int(r.block): r for r in b if r.time == min(x.time for x in b)}
end = {int(r.block): r for r in b if r.time == tEnd}
dev = [abs(end[k].x - start[k].x)/d for k in (1, 2)]
print('%s%d samples compared; largest difference: position %.3g d, velocity '
      '%.3g u_ref; sideways travel of the falling disks %.3g d, %.3g d'
      % ('serial against parallel: ' if same else 'on the plane against inside: ',
         n, worstX/d, worstV/uRef, dev[0], dev[1]))
if n < 3*100:
    c.fail('only %d samples in common' % n)
if worstX > 1e-6*d:
    c.fail('positions differ by %.3g d (allowed 1e-6 d)' % (worstX/d))
if worstV > 1e-4*uRef:
    c.fail('velocities differ by %.3g u_ref (allowed 1e-4)' % (worstV/uRef))
if min(dev) < 0.1:
    c.fail('the falling disks were not deflected (%.3g d, %.3g d): no '
           'collision' % tuple(dev))
sys.exit(c.done())
