# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Helpers of the functionObjects checks (tests/regression/functionObjects):
minimal readers for the ASCII OpenFOAM
files it uses (fields with a nonuniform or uniform internalField;
postProcessing tables) and the check/report of a number against its allowed
range."""
import re
import numpy as np

import blockTables


def read_internal_field(path, ncells):
    """internalField of a volScalarField or volVectorField as an array
    (ncells,) or (ncells, 3)."""
    text = open(path).read()
    m = re.search(r'internalField\s+uniform\s+([^;]+);', text)
    if m:
        v = m.group(1).strip()
        if v.startswith('('):
            vec = np.array([float(x) for x in v.strip('()').split()])
            return np.tile(vec, (ncells, 1))
        return np.full(ncells, float(v))
    m = re.search(r'internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(',
                  text)
    if not m:
        raise RuntimeError('no internalField in ' + path)
    kind, n = m.group(1), int(m.group(2))
    body = text[m.end():]
    lines = body.split('\n', n + 1)
    if lines[0].strip() == '':
        lines = body.lstrip('\n').split('\n', n + 1)
    if kind == 'scalar':
        vals = np.array(lines[:n], dtype=float)
    else:
        vals = np.array([l.strip().strip('()').split() for l in lines[:n]],
                        dtype=float)
    if len(vals) != ncells:
        raise RuntimeError('%s: %d values, expected %d' % (path, len(vals),
                                                           ncells))
    return vals


def read_table(path):
    """A postProcessing table (tools/blockTables.py): (column names, rows as
    2D array, header lines)."""
    t = blockTables.read(path)
    return t.names, t.array(), t.comments


def write_field(path, name, cls, dims, values, boundary):
    """Write a field with a nonuniform internalField."""
    with open(path, 'w') as f:
        f.write('FoamFile { version 2.0; format ascii; class %s; '
                'object %s; }\n' % (cls, name))
        f.write('dimensions %s;\n' % dims)
        f.write('internalField nonuniform List<%s> %d\n(\n'
                % ('vector' if values.ndim == 2 else 'scalar', len(values)))
        for v in values:
            if values.ndim == 2:
                f.write('(%.17g %.17g %.17g)\n' % tuple(v))
            else:
                f.write('%.17g\n' % v)
        f.write(');\nboundaryField\n{\n%s\n}\n' % boundary)


failures = []


def check(what, value, lo, hi):
    """Print a check and its allowed range; remember failures."""
    ok = lo <= value <= hi
    print('%-58s %-4s %.6g (allowed %.3g .. %.3g)'
          % (what, 'ok' if ok else 'FAIL', value, lo, hi))
    if not ok:
        failures.append(what)


def report(what):
    """Exit status 0 when every check passed."""
    if failures:
        print('FAILED: %d checks: %s' % (len(failures), ', '.join(failures)))
        return 1
    print('all %s passed' % what)
    return 0
