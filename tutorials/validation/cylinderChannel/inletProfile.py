# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Write the parabolic inlet profile of Schäfer & Turek's 2D-2 case,
U(y) = 4 Um y (H - y)/H^2, into the inlet patch of 0/U as a nonuniform
List<vector>, at the inlet's face centres read from constant/polyMesh
(ascii, as blockMesh writes it with this case's controlDict). Replaces the
inlet's value entry, whatever it holds (uniform (0 0 0) from 0.orig, or
the coarse mesh's staircase after mapFields).

Usage: inletProfile.py [Um [H [patch]]]  (in the case folder; defaults 1.5,
0.41, inlet)"""
import re
import sys

Um = float(sys.argv[1]) if len(sys.argv) > 1 else 1.5
H = float(sys.argv[2]) if len(sys.argv) > 2 else 0.41
patch = sys.argv[3] if len(sys.argv) > 3 else 'inlet'


def foam_list(path):
    """The entries of the (single) top-level list of an ascii polyMesh file,
    one string per entry, without the outer parentheses."""
    text = open(path).read()
    text = text[text.index('}', text.index('FoamFile')) + 1:]
    text = re.sub(r'//.*', '', text)
    m = re.search(r'(\d+)\s*\(', text)
    n = int(m.group(1))
    body = text[m.end():]
    items = re.findall(r'\d*\(([^()]*)\)', body)[:n]
    assert len(items) == n, path
    return items


points = [[float(v) for v in p.split()] for p in foam_list('constant/polyMesh/points')]
faces = [[int(v) for v in f.split()] for f in foam_list('constant/polyMesh/faces')]
bnd = open('constant/polyMesh/boundary').read()
m = re.search(r'\b' + patch + r'\s*\{([^}]*)\}', bnd)
nFaces = int(re.search(r'nFaces\s+(\d+);', m.group(1)).group(1))
start = int(re.search(r'startFace\s+(\d+);', m.group(1)).group(1))

values = []
for f in faces[start:start + nFaces]:
    y = sum(points[i][1] for i in f)/len(f)
    values.append('(%.10g 0 0)' % (4*Um*y*(H - y)/H**2))

s = open('0/U').read()
m = re.search(r'\n\s*' + patch + r'\s*\{[^}]*?(value\s[^;]*;)', s)
field = ('value           nonuniform List<vector>\n%d\n(\n%s\n);'
         % (len(values), '\n'.join(values)))
s = s[:m.start(1)] + field + s[m.end(1):]
open('0/U', 'w').write(s)
print('inletProfile: %d faces of %s, U from %.6g to %.6g m/s'
      % (len(values), patch, min(float(v[1:].split()[0]) for v in values),
         max(float(v[1:].split()[0]) for v in values)))
