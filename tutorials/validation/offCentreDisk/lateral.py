# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The off-centre disk's offset from the centreline over its fall (in the
tutorial's folder, the run in case/): writes lateral.dat (t, t/t_ref,
x - x_c, (x - x_c)/offset), prints the offset left at the end of the fall.

Usage: lateral.py offset"""
import math
import os
import sys

try:
    import blockTables
except ImportError:     # run without the project's bsPython (etc/RunFunctions)
    sys.path.insert(0, os.path.join(os.environ.get('BLOCKSETTLING_PROJECT', ''),
                                    'tools'))
    import blockTables

off = float(sys.argv[1])
d, g, ratio = 0.0025, 9.81, 1.25
tRef = d/math.sqrt(math.pi*d/2*(ratio - 1)*g)
rows = blockTables.blockState('case').records()
with open('lateral.dat', 'w') as f:
    f.write('# t t/t_ref x-x_c (x-x_c)/offset\n')
    for r in rows:
        x = r.x - 0.01
        f.write('%.8g %.6g %.8g %.6g\n' % (r.time, r.time/tRef, x, x/off))
last = [r for r in rows if r.y > 0.004] or rows
x = last[-1].x - 0.01
print('offset at release %.4g m, at t/t_ref = %.3g (centre 4 mm above the bottom): %.4g m = %.3f of the release offset'
      % (off, last[-1].time/tRef, x, x/off))
