# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/pile: the pile of 20 squares at rest: spurious currents,
creeping, energy, the corner block (run from the case folder)."""
import math
import sys

import checks

g, d, ratio, r = 9.81, 0.0025, 2.0, 0.000625
rho = 2000.0
m = rho*4*math.pi*r*r*0.0003125      # 4 elements (no overlap)
uRef = checks.uRef(d, ratio, g)
log = checks.logSeries()
uLiq, co = log['uLiquid'], [c for _, c in log['courant']]
rows = checks.blockRows()
c = checks.Report()
blocks = sorted(set(int(x.block) for x in rows))
if len(blocks) != 20:
    c.fail('%d blocks in the block table, expected 20' % len(blocks))
times = sorted(set(x.time for x in rows))
tEnd = times[-1]
ke = {}
for x in rows:
    ke[x.time] = ke.get(x.time, 0) + 0.5*m*(x.vx**2 + x.vy**2 + x.vz**2)
t0 = min(tt for tt in times if tt >= 0.2)
ref = {int(x.block): x for x in rows if abs(x.time - t0) < 1e-12}
drift = max(math.hypot(x.x - ref[int(x.block)].x, x.y - ref[int(x.block)].y)
            for x in rows if x.time >= 0.2)
keMid = max(v for tt, v in ke.items() if 0.2 <= tt <= 0.4)
keLate = max(v for tt, v in ke.items() if tt >= 0.4)
late = [u for (tt, u) in uLiq if tt >= 0.2]
uMax = max(late) if late else float('nan')
corner = [x for x in rows if int(x.block) == 0]
cMin = min(min(x.x, x.y) for x in corner if x.time >= 0.2)/(2*r)
cMax = max(max(x.x, x.y) for x in corner if x.time >= 0.2)/(2*r)
outside = [x for x in rows if not (2*r*0.99 <= x.x <= 0.02 - 2*r*0.99 and 2*r*0.99 <= x.y <= 0.06)]
print('%d steps, Courant number max %.4g' % (len(co), max(co)))
print('max |U| in the liquid for t >= 0.2 s: %.3g m/s = %.3g %% of u_ref (%.4g m/s)'
      % (uMax, 100*uMax/uRef, uRef))
print('largest displacement of a block after t = 0.2 s: %.3g m = %.3g r' % (drift, drift/r))
print('kinetic energy: max over 0.2..0.4 s %.3g J, over 0.4..%.2g s %.3g J' % (keMid, tEnd, keLate))
print('corner block: centre %.5f..%.5f of its half-size from the walls' % (cMin, cMax))
if not uMax < 1e-3*uRef:
    c.fail('spurious velocity %.3g m/s, allowed < %.3g (0.1%% u_ref)' % (uMax, 1e-3*uRef))
if not drift < 1e-3*r:
    c.fail('a block crept by %.3g r, allowed < 1e-3 r' % (drift/r))
if not (keLate <= max(keMid, 1e-18)):
    c.fail('kinetic energy grew from %.3g to %.3g J' % (keMid, keLate))
if not (cMin >= 0.99 and cMax <= 1.001):
    c.fail('corner block at %.5f..%.5f of its half-size from the walls, allowed [0.99, 1.001]' % (cMin, cMax))
if outside:
    c.fail('%d block states outside the channel' % len(outside))
sys.exit(c.done())
