# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/periodicChannel: makes a makeCase case periodic along x (run
from its folder): writeCase.py X0 writes the 2 cm x 2 cm channel with cyclic
patches left and right (cells of d/8), the fields' cyclic entries, and three
disks placed about x = X0 (see Allrun)."""
import re
import sys

import sceneCase

x0 = float(sys.argv[1])
W, H = 0.02, 0.02
h = 0.0025/8
n = int(round(W/h))
dz = h

mesh = '''FoamFile
{
    version 2.0; format ascii; class dictionary; object blockMeshDict;
}
scale 1;
vertices
(
    (0 0 0) (%(W)g 0 0) (%(W)g %(H)g 0) (0 %(H)g 0)
    (0 0 %(dz).10g) (%(W)g 0 %(dz).10g) (%(W)g %(H)g %(dz).10g) (0 %(H)g %(dz).10g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(n)d %(n)d 1) simpleGrading (1 1 1) );
boundary
(
    walls { type wall; faces ((0 1 5 4) (3 7 6 2)); }
    left { type cyclic; neighbourPatch right; faces ((0 4 7 3)); }
    right { type cyclic; neighbourPatch left; faces ((1 2 6 5)); }
    frontAndBack { type empty; faces ((0 3 2 1) (4 5 6 7)); }
);
''' % dict(W=W, H=H, dz=dz, n=n)
open('system/blockMeshDict', 'w').write(mesh)

for name in ['U', 'p_rgh', 'nut']:
    path = '0/' + name
    text = open(path).read()
    text = re.sub(r'\n(\s*)walls(\s*\n\s*\{[^}]*\})',
                  r'\n\1walls\2\n\1"(left|right)"\n\1{\n\1    type cyclic;\n\1}',
                  text, count=1)
    open(path, 'w').write(text)


def wrap(x):
    return x % W


# a disk resting near the bed across x0, one falling onto it from the left,
# one from the right a little later (they strike it and each other)
disks = [(x0, 0.0014, 0.0), (x0 - 0.0022, 0.006, 0.0),
         (x0 + 0.0016, 0.0105, 0.0)]
sceneCase.set_list('constant/blockProperties', 'blocks', [
    '{ shape disk; material disk; position (%.10g %.10g 0); angle 0; }'
    % (wrap(x), y) for (x, y, _) in disks])

# Solved to round-off (the two runs' meshes differ by a shift, so their
# solvers stop at different iterates: at the tutorial's tolerances the
# runs differ by 3.5e-4 d after the collisions, at these by 7e-10 d)
path = 'system/fvSolution'
text = open(path).read()
text = re.sub(r'tolerance\s+[0-9.e+-]+;', 'tolerance 1e-13;', text)
text = re.sub(r'relTol\s+[0-9.e+-]+;', 'relTol 0;', text)
open(path, 'w').write(text)
