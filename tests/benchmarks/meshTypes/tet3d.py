# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The 3D case of meshTypes/Allrun: tet3d.py DIR BLOCKS writes a closed box
2 x 3 x 2 cm (walls all round, the settling disk's liquid and g) for
blockSettlingFoam, not meshed, with one sphere of d = 5 mm (density 1250)
released at (1, 2, 1) cm when BLOCKS is 1, none when 0 (the mesh comes from
gmsh: box.geo beside it)."""
import sys

import sceneCase

case, n = sys.argv[1], int(sys.argv[2])
blocks = [{'shape': 'ball', 'material': 'm',
           'position': '(0.01 0.02 0.01)'}] if n else []
sceneCase.write_case(
    case, (0.02, 0.03, 0.02), (16, 24, 16),
    {'dem': {'contactModel': 'linearSpringDashpot',
             'youngsModulusScale': 1e-3, 'stepFraction': 0.02},
     'materials': {'m': {'density': 1250, 'youngsModulus': 1e9,
                         'poissonRatio': 0.3, 'friction': 0.3,
                         'restitution': 0.5}},
     'shapes': {'ball': {'type': 'elements',
                         'elements': '((0 0 0 0.0025))'}},
     'blocks': blocks},
    {'maxBlockCourant': 0.25, 'maxVelocity': 1}, three_d=True,
    end_time=6e-4 if n == 0 else 0.05, delta_t=1.2e-4, max_delta_t=2e-3)
