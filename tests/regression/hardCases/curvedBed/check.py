# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/curvedBed: the disks' rest and overlap against the bed's
geometry (run from the case folder): check.py mound|bowl."""
import math
import sys

import checks

bed = sys.argv[1]
r, W = 0.00125, 0.03
g, d, ratio = 9.81, 0.0025, 2.0
rows = checks.blockRows()
log = checks.logSeries()
c = checks.Report()


def bedDistance(x, y):
    """Distance of a disk centre from the bed (negative below it)."""
    if bed == 'mound':
        # slopes from (0, 0) and (W, 0) up to (W/2, 0.01)
        if x <= W/2:
            a, b = (0.0, 0.0), (W/2, 0.01)
        else:
            a, b = (W/2, 0.01), (W, 0.0)
        tx, ty = b[0] - a[0], b[1] - a[1]
        L = math.hypot(tx, ty)
        t = max(0.0, min(1.0, ((x - a[0])*tx + (y - a[1])*ty)/L**2))
        px, py = a[0] + t*tx, a[1] + t*ty
        side = (-ty*(x - a[0]) + tx*(y - a[1]))
        dist = math.hypot(x - px, y - py)
        return dist if side >= 0 else -dist
    # bowl: circle through (0, 6 mm), (W/2, 0), (W, 6 mm)
    R = ((W/2)**2 + 0.006**2)/(2*0.006)
    return R - math.hypot(x - W/2, y - R)


blocks = sorted(set(int(x.block) for x in rows))
tEnd = max(x.time for x in rows)
worst = max(r - bedDistance(x.x, x.y) for x in rows)
print('%s: %d disks, to t = %g s; largest overlap with the bed %.3g r'
      % (bed, len(blocks), tEnd, worst/r))
if worst > 0.02*r:
    c.fail('a disk overlapped the bed by %.3g r, allowed 0.02 r' % (worst/r))
for b in blocks:
    last = [x for x in rows if int(x.block) == b and x.time == tEnd][0]
    speed = math.hypot(last.vx, last.vy)
    if bed == 'mound':
        # at rest against the side wall and the slope
        wallGap = (last.x if last.x < W/2 else W - last.x) - r
        slopeGap = bedDistance(last.x, last.y) - r
        print('disk %d at (%.6g, %.6g) m, speed %.3g m/s: %.3g r from the side '
              'wall, %.3g r from the slope'
              % (b, last.x, last.y, speed, wallGap/r, slopeGap/r))
        if abs(wallGap) > 0.02*r or abs(slopeGap) > 0.02*r:
            c.fail('disk %d is not at rest in the corner of the wall and the '
                   'slope (gaps %.3g r, %.3g r; allowed 0.02 r)'
                   % (b, wallGap/r, slopeGap/r))
    else:
        # released 7.2 r left of the lowest point: rolls past it, and the
        # liquid damps the rocking (slow near the bottom, where the slope
        # vanishes)
        off = math.hypot(last.x - W/2, last.y - r)
        xMax = max(x.x for x in rows if int(x.block) == b)
        print('disk %d at (%.6g, %.6g) m, speed %.3g m/s: %.3g r from the '
              'lowest point; rolled to %.3g r past it'
              % (b, last.x, last.y, speed, off/r, (xMax - W/2)/r))
        if off > 0.3*r:
            c.fail('disk %d ended %.3g r from the bowl\'s lowest point, allowed '
                   '0.3 r' % (b, off/r))
        if not xMax > W/2:
            c.fail('disk %d did not roll past the lowest point' % b)
    if speed > 0.01*checks.uRef(d, ratio, g):
        c.fail('disk %d still moves at %.3g m/s (allowed 1 %% of u_ref)' % (b, speed))
outside = [x for x in rows if not (0 < x.x < W and 0 < x.y < 0.03)]
if outside:
    c.fail('%d disk states outside the channel' % len(outside))
uMax = max(u for _, u in log['uLiquid'])
print('largest liquid velocity %.3g m/s' % uMax)
if not uMax < 2*checks.uRef(d, ratio, g):
    c.fail('liquid velocity %.3g m/s above 2 u_ref' % uMax)
sys.exit(c.done())
