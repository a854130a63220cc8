#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Write ranges.<variant> from a run of this regression check.

Usage:
    makeRanges.py <work dir of ./Allrun> <commit> <date>

Reads <work>/<variant>/leafMotion.dat for the LES and laminar variants and
writes ranges.LES and ranges.laminar beside this script: reversal counts at
least 2 (the issue's leaf-motion criterion), the other numbers the stored
value within a tolerance, meanNutStar 0 for laminar; and ranges.ratio, the
LES/laminar ratio of the high-frequency shares within 10 %.
"""
import os
import sys

TOL = (('periodStar', 0.10), ('descentStar', 0.05), ('fallStar', 0.05),
       ('highFrequencyShare', 0.15), ('meanNutStar', 0.10))


def read(path):
    return {l.split()[0]: float(l.split()[1]) for l in open(path)
            if l.strip() and not l.startswith('#')}


def main(work, commit, date):
    here = os.path.dirname(os.path.abspath(__file__))
    shares = {}
    for v in ('LES', 'laminar'):
        d = read(os.path.join(work, v, 'leafMotion.dat'))
        shares[v] = d['highFrequencyShare']
        with open(os.path.join(here, 'ranges.' + v), 'w') as f:
            f.write('# Allowed ranges of the %s variant of tutorials/singleBlockSettling -test\n'
                    '# (16 cells per L, t = 1.1 s), made on %s at commit %s with\n'
                    '# tests/regression/singleBlockSettling/Allrun and makeRanges.py\n'
                    '# (tools/leafMotion.py). Reversal counts: at least 2 (the leaf motion\n'
                    '# of the issue); the stored run had %d and %d. Other numbers: the\n'
                    '# stored value within the tolerance given.\n'
                    % (v, date, commit, d['tiltReversals'], d['lateralReversals']))
            f.write('tiltReversals      2 -\nlateralReversals   2 -\n')
            for k, tol in TOL:
                if k == 'meanNutStar' and v == 'laminar':
                    f.write('meanNutStar        0 1e-30   # laminar: no SGS viscosity\n')
                    continue
                f.write('%-18s %.6g %.6g   # stored %.6g, +/- %d %%\n'
                        % (k, d[k]*(1 - tol), d[k]*(1 + tol), d[k], round(tol*100)))
    r = shares['LES']/shares['laminar']
    with open(os.path.join(here, 'ranges.ratio'), 'w') as f:
        f.write('# High-frequency share of the LES variant over the laminar one\n'
                '# (made on %s at commit %s with makeRanges.py): stored %.4g, +/- 10 %%\n'
                'highFrequencyRatio %.6g %.6g\n' % (date, commit, r, r*0.9, r*1.1))
    print('highFrequencyShare LES/laminar = %.4g' % r)


if __name__ == '__main__':
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
