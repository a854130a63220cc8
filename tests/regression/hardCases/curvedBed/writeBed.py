# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/curvedBed: writes the bed's mesh (system/blockMeshDict), the
bed patch into the fields of 0/ and the disks (constant/blockProperties)
of a makeCase case, run from its folder: writeBed.py mound|bowl."""
import re
import sys

import sceneCase

bed = sys.argv[1]
h = 0.0025/8                     # d/8
W, H, dz = 0.03, 0.03, h
r = 0.00125

header = '''FoamFile
{
    version 2.0; format ascii; class dictionary; object blockMeshDict;
}
scale 1;
'''


def cells(length):
    return max(1, int(round(length/h)))


if bed == 'mound':
    top = 0.01                   # the ridge's height at x = W/2
    xm = W/2
    verts = [(0, 0), (xm, top), (xm, H), (0, H), (W, 0), (W, H)]
    blocks = [((0, 1, 2, 3), cells(xm), cells(H - top/2)),
              ((1, 4, 5, 2), cells(xm), cells(H - top/2))]
    edges = ''
    bedFaces = [(0, 1), (1, 4)]
    sides = [(3, 0), (4, 5)]
    tops = [(2, 3), (5, 2)]
    disks = [(0.008, 0.02), (W - 0.008, 0.02)]
else:
    depth = 0.006
    verts = [(0, depth), (W, depth), (W, H), (0, H)]
    blocks = [((0, 1, 2, 3), cells(W), cells(H - depth/2))]
    edges = ('edges\n(\n    arc 0 1 (%g 0 0)\n    arc 4 5 (%g 0 %g)\n);\n'
             % (W/2, W/2, dz))
    bedFaces = [(0, 1)]
    sides = [(3, 0), (1, 2)]
    tops = [(2, 3)]
    disks = [(0.006, 0.012)]

n = len(verts)
out = [header, 'vertices\n(\n']
for z in (0, dz):
    for (x, y) in verts:
        out.append('    (%.10g %.10g %.10g)\n' % (x, y, z))
out.append(');\nblocks\n(\n')
for (v, nx, ny) in blocks:
    out.append('    hex (%d %d %d %d %d %d %d %d) (%d %d 1) simpleGrading (1 1 1)\n'
               % (v + tuple(i + n for i in v) + (nx, ny)))
out.append(');\n' + edges + 'boundary\n(\n')


def quads(pairs):
    return ''.join('            (%d %d %d %d)\n' % (a, b, b + n, a + n)
                   for (a, b) in pairs)


out.append('    bed\n    {\n        type wall;\n        faces\n        (\n'
           + quads(bedFaces) + '        );\n    }\n')
out.append('    walls\n    {\n        type wall;\n        faces\n        (\n'
           + quads(sides + tops) + '        );\n    }\n')
front = ''.join('            (%d %d %d %d)\n' % (v[0], v[3], v[2], v[1])
                for (v, _, _) in blocks)
back = ''.join('            (%d %d %d %d)\n' % tuple(i + n for i in v)
               for (v, _, _) in blocks)
out.append('    frontAndBack\n    {\n        type empty;\n        faces\n'
           '        (\n' + front + back + '        );\n    }\n);\n')
open('system/blockMeshDict', 'w').write(''.join(out))

# The bed: like the walls in every field
for name in ['U', 'p_rgh', 'nut']:
    path = '0/' + name
    try:
        text = open(path).read()
    except IOError:
        continue
    text = re.sub(r'\n(\s*)walls(\s*\n)', r'\n\1"(walls|bed)"\2', text, count=1)
    open(path, 'w').write(text)

# The disks
sceneCase.set_list('constant/blockProperties', 'blocks', [
    '{ shape disk; material disk; position (%.10g %.10g 0); angle 0; }'
    % (x, y) for (x, y) in disks])
