# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Write the linear Couette profile between the wall velocities into 0/U
(cell centres of the single-block mesh: x fastest, then y, then z).

Usage: couetteProfile.py nx ny nz uBottom uTop  (in the case folder)"""
import sys

nx, ny, nz = (int(a) for a in sys.argv[1:4])
uB, uT = float(sys.argv[4]), float(sys.argv[5])
lines = ['%d' % (nx*ny*nz), '(']
for k in range(nz):
    for j in range(ny):
        u = uB + (uT - uB)*(j + 0.5)/ny
        lines += ['(%.10g 0 0)' % u]*nx
lines += [')']
s = open('0/U').read()
s = s.replace('internalField   uniform (0 0 0);', 'internalField   nonuniform List<vector>\n' + '\n'.join(lines) + ';')
open('0/U', 'w').write(s)
