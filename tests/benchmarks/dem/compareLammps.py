# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""clumpDEM against LAMMPS on the same pile: the rates of both runs.

Run by dem/Allrun (bsPython, from its folder)."""
import sys
wall, steps, atoms = map(float, sys.argv[1].split())
cpu = float(sys.argv[2])
f = sys.argv[3].split()
d = dict(zip(f[0::2], f[1::2]))
mineCpu = float(d['elementSteps/s'])
mineWall = float(d['nElements'])*float(d['steps'])/float(d['wallSeconds'])
lWall = atoms*steps/wall
lCpu = atoms*steps/cpu      # includes LAMMPS set-up: a slight under-estimate
print("LAMMPS elementSteps/s %.4g (loop wall time %.3g s), %.4g per CPU second"
      % (lWall, wall, lCpu))
print("ratio clumpDEM/LAMMPS: %.2f (CPU), %.2f (wall)"
      % (mineCpu/lCpu, mineWall/lWall))
