#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Fall velocity of a settling disk and its terminal value.

Usage: terminalVelocity.py CASE d rhoRatio g [ref] [t0 t1]

    CASE        the case folder: its block table
                postProcessing/blocks/<t>/blockState.dat, the series of all
                its start times joined, each one up to the start of the
                next (a run continued from a written time starts a new
                <t>/blockState.dat; what a stopped run wrote after its last
                written time is replaced by the continuation;
                tools/blockTables.py); or one blockState.dat file
    d           disk diameter [m]
    rhoRatio    rho_s/rho_f
    g           |g| [m/s2]
    ref         reference terminal velocity / u_ref (default 0.570,
                Koblitz et al. 2017 as digitised, docs/method.md section 7)
    t0 t1       averaging window in t/t_ref (default 20 25)

u_ref = sqrt(pi d/2 (rho_s/rho_f - 1) g), t_ref = d/u_ref.
Writes fallVelocity.dat (t, t/t_ref, v_fall, v_fall/u_ref, x, y) and, with
matplotlib, fallVelocity.png; prints the terminal velocity (mean fall
velocity over t0 <= t/t_ref <= t1) and its error against ref.
"""
import math
import os
import sys

try:
    import blockTables
except ImportError:     # run without the project's bsPython (etc/RunFunctions)
    sys.path.insert(0, os.path.join(os.environ.get('BLOCKSETTLING_PROJECT', ''),
                                    'tools'))
    import blockTables


def readSeries(path, block=0):
    """(t, x, y, vy) of one block of the case (or table) path."""
    rows = blockTables.blockState(path).where(block=block).records()
    return [(r.time, r.x, r.y, r.vy) for r in rows]


def main(argv):
    if len(argv) < 5:
        sys.stderr.write(__doc__)
        return 2
    path = argv[1]
    d, ratio, g = float(argv[2]), float(argv[3]), float(argv[4])
    ref = float(argv[5]) if len(argv) > 5 else 0.570
    t0 = float(argv[6]) if len(argv) > 6 else 20.0
    t1 = float(argv[7]) if len(argv) > 7 else 25.0

    uRef = math.sqrt(math.pi*d/2*(ratio - 1)*g)
    tRef = d/uRef

    rows = [(t, t/tRef, -vy, -vy/uRef, x, y)
            for t, x, y, vy in readSeries(path)]

    with open('fallVelocity.dat', 'w') as out:
        out.write('# u_ref = %.6g m/s, t_ref = %.6g s\n' % (uRef, tRef))
        out.write('# t t/t_ref v_fall v_fall/u_ref x y\n')
        for r in rows:
            out.write('%.8g %.8g %.8g %.8g %.8g %.8g\n' % r)

    window = [r[3] for r in rows if t0 <= r[1] <= t1]
    print('u_ref = %.6g m/s, t_ref = %.6g s, %d samples, last t/t_ref = %.3g'
          % (uRef, tRef, len(rows), rows[-1][1] if rows else 0))
    if not window:
        print('terminal velocity: no samples in t/t_ref = %g..%g' % (t0, t1))
        return 1
    vt = sum(window)/len(window)
    err = (vt - ref)/ref
    print('terminal velocity = %.6g m/s = %.5f u_ref (reference %.3f u_ref),'
          ' error = %+.2f %%' % (vt*uRef, vt, ref, 100*err))
    print('spread over the window: min %.5f max %.5f u_ref'
          % (min(window), max(window)))
    with open('terminalVelocity', 'w') as out:
        out.write('%.8g %.8g %.8g\n' % (vt, vt*uRef, err))

    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        plt.plot([r[1] for r in rows], [r[3] for r in rows], label='computed')
        plt.axhline(ref, color='k', ls='--', label='reference %.3f' % ref)
        plt.axvspan(t0, t1, color='0.9')
        plt.xlabel('t/t_ref')
        plt.ylabel('v_fall/u_ref')
        plt.legend()
        plt.savefig('fallVelocity.png', dpi=100)
    except ImportError:
        pass
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
