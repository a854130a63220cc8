# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The depositProfile function object's 3D height map against the tutorial's
own (tools/flume3D.py, from the block table) at the last written time.

    compareMap.py CASE DEPOSIT

CASE/postProcessing/mound/<last time>/heightMap.dat (its header: area,
peakHeight, peakS, peakT) against DEPOSIT (deposit3D.dat: peakHeight, peakX,
peakZ, footprint): the peak within 2 mm in height and 1 cm in position, the
covered area within 15 % (the two grids: 1 mm and 1.5 mm), and a cross
section through the peak (crossSection.dat) whose top is the peak. Prints
PASS/FAIL lines; exit 1 on FAIL."""
import glob
import os
import sys

import blockTables


def main(case, depositFile):
    times = sorted(glob.glob(os.path.join(case, 'postProcessing', 'mound', '*', 'heightMap.dat')),
                   key=lambda p: float(os.path.basename(os.path.dirname(p))))
    if not times:
        print('FAIL: no postProcessing/mound/<time>/heightMap.dat')
        return 1
    last = times[-1]
    m = {k: float(v) for k, v in blockTables.read(last).header.items()}
    d = {}
    with open(depositFile) as f:
        for line in f:
            w = line.split()
            if len(w) == 2:
                d[w[0]] = float(w[1])
    section = blockTables.read(os.path.join(os.path.dirname(last), 'crossSection.dat'))
    section = list(zip(section['t'], section['H'])) if len(section) else []
    checks = [
        ('peak height %.4g m against %.4g m' % (m.get('peakHeight', -1), d['peakHeight']),
         abs(m.get('peakHeight', -1) - d['peakHeight']) <= 2e-3),
        ('peak at (%.4g, %.4g) m against (%.4g, %.4g) m'
         % (m.get('peakS', 1e9), m.get('peakT', 1e9), d['peakX'], d['peakZ']),
         abs(m.get('peakS', 1e9) - d['peakX']) <= 0.01 and abs(m.get('peakT', 1e9) - d['peakZ']) <= 0.01),
        ('covered area %.4g m2 against %.4g m2' % (m.get('area', -1), d['footprint']),
         abs(m.get('area', -1) - d['footprint']) <= 0.15*d['footprint']),
        ('cross section top %.4g m' % max([h for _, h in section] or [-1]),
         section and abs(max(h for _, h in section) - m.get('peakHeight', -1)) <= 1e-9),
    ]
    status = 0
    for text, ok in checks:
        print('%s: height map (%s) %s' % ('PASS' if ok else 'FAIL', os.path.relpath(last, case), text))
        status |= 0 if ok else 1
    return status


if __name__ == '__main__':
    sys.exit(main(sys.argv[1], sys.argv[2]))
