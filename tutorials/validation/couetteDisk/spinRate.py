# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The disk's spin against gamma_dot/2 (in the case folder): writes
spin.dat (t, omega_z, omega_z/(-gamma_dot/2)) and spinRate (the mean ratio
over the last third of the run), prints it.

Usage: spinRate.py uBottom uTop H"""
import os
import sys

try:
    import blockTables
except ImportError:     # run without the project's bsPython (etc/RunFunctions)
    sys.path.insert(0, os.path.join(os.environ.get('BLOCKSETTLING_PROJECT', ''),
                                    'tools'))
    import blockTables

uB, uT, H = map(float, sys.argv[1:4])
gamma = (uT - uB)/H
target = -gamma/2          # U_x = gamma y: vorticity -gamma
rows = blockTables.blockState('.').records()
with open('spin.dat', 'w') as f:
    f.write('# t omega_z omega_z/(-gamma_dot/2), gamma_dot = %.6g 1/s\n' % gamma)
    for r in rows:
        f.write('%r %r %.6g\n' % (r.time, r.omega_z, r.omega_z/target))
tEnd = rows[-1].time
late = [r.omega_z/target for r in rows if r.time >= 2*tEnd/3]
ratio = sum(late)/len(late)
print('gamma_dot = %.6g 1/s, spin omega_z/(-gamma_dot/2) = %.5f (mean over t >= %.3g s), error %+.2f %%'
      % (gamma, ratio, 2*tEnd/3, 100*(ratio - 1)))
open('spinRate', 'w').write('%.8g\n' % ratio)
