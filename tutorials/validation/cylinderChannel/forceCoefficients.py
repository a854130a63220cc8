#!/usr/bin/python3
# Drag and lift of the fixed cylinder (Schäfer & Turek 1996, 2D-2) from the
# block table of a cylinderChannel case.
#
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""c_D(t), c_L(t) and St of the fixed cylinder of a cylinderChannel case.

Usage: forceCoefficients.py CASE DZ [--periods K] [--D 0.1] [--Umean 1]
       [--rho 1]

Reads Fhydro_x, Fhydro_y of block 0 every step (blockState.dat, through
blockTables), divides them by the mesh depth DZ (the DEM's forces of a 2D
case are per that depth) and forms c_D = 2 F_x/(rho U^2 D), c_L = 2 F_y/(rho
U^2 D) per unit length. The lift's upward zero crossings (linear
interpolation between steps) give the periods; over the last K of them
(default 5) the script takes c_D,max, c_L,max and St = D/(U T) with T their
mean period, and prints them against the published ranges (c_D,max
3.22-3.24, c_L,max 0.99-1.01, St 0.295-0.305) with the error against the
nearer end of each range, and the spread over those periods (how periodic
the end of the run is). The maxima are those of the running median over
--median M steps (default 11, centred): the force of a step jumps where
the time step changes by a percent or more (the Courant control, a write
time) and relaxes over about ten steps, and the maxima of the raw series,
also printed, are those jumps. Writes CASE/forceCoefficients.dat (t c_D c_L) and
CASE/forceCoefficients.png."""
import argparse
import os

import numpy as np

import blockTables

RANGES = (('c_D,max', 3.22, 3.24), ('c_L,max', 0.99, 1.01), ('St', 0.295, 0.305))


def error(value, low, high):
    """Relative error against the nearer end of [low, high]; 0 inside."""
    if value < low:
        return (value - low)/low
    if value > high:
        return (value - high)/high
    return 0.0


def running_median(y, m):
    """Centred running median over m steps (fewer at the ends)."""
    h = m//2
    return np.array([np.median(y[max(0, i - h):i + h + 1]) for i in range(len(y))])


def up_crossings(t, y):
    """Times at which y crosses zero upwards, linearly interpolated."""
    i = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    return t[i] - y[i]*(t[i + 1] - t[i])/(y[i + 1] - y[i])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('case')
    ap.add_argument('dz', type=float, help='mesh depth [m]')
    ap.add_argument('--periods', type=int, default=5)
    ap.add_argument('--median', type=int, default=11)
    ap.add_argument('--D', type=float, default=0.1)
    ap.add_argument('--Umean', type=float, default=1.0)
    ap.add_argument('--rho', type=float, default=1.0)
    a = ap.parse_args()

    tab = blockTables.blockState(a.case).where(block=0)
    t = np.asarray(tab.col('time'), float)
    keep = t > 0
    t = t[keep]
    scale = 2/(a.rho*a.Umean**2*a.D)/a.dz
    cD = scale*np.asarray(tab.col('Fhydro_x'), float)[keep]
    cL = scale*np.asarray(tab.col('Fhydro_y'), float)[keep]
    np.savetxt(os.path.join(a.case, 'forceCoefficients.dat'),
               np.column_stack((t, cD, cL)), fmt='%.10g',
               header='t [s]  c_D  c_L  (2 F/(rho U_mean^2 D), F per unit '
                      'length = Fhydro/%g)' % a.dz)

    cDm, cLm = running_median(cD, a.median), running_median(cL, a.median)
    tc = up_crossings(t, cL)
    n = min(a.periods, len(tc) - 1)
    print('cylinderChannel: %d steps to t = %.4g s, %d upward zero crossings '
          'of c_L' % (len(t), t[-1], len(tc)))
    if n < 2:
        print('no periodic state: fewer than 3 upward zero crossings of c_L '
              '(run longer)')
        values = None
    else:
        t0, t1 = tc[-n - 1], tc[-1]
        T = np.diff(tc[-n - 1:])
        win = (t >= t0) & (t <= t1)
        cDmax = [cDm[(t >= p) & (t <= q)].max() for p, q in zip(tc[-n - 1:-1], tc[-n:])]
        cLmax = [cLm[(t >= p) & (t <= q)].max() for p, q in zip(tc[-n - 1:-1], tc[-n:])]
        values = (cDm[win].max(), cLm[win].max(), a.D/(a.Umean*T.mean()))
        print('last %d periods, t = %.4g to %.4g s (%d steps): T = %.5g s '
              '(%.5g to %.5g), per period c_D,max %.4f to %.4f, c_L,max %.4f '
              'to %.4f (median of %d steps), mean c_D %.4f, c_L %.4f to %.4f'
              % (n, t0, t1, win.sum(), T.mean(), T.min(), T.max(), min(cDmax),
                 max(cDmax), min(cLmax), max(cLmax), a.median, cD[win].mean(),
                 cLm[win].min(), cLm[win].max()))
        print('raw maxima (single steps): c_D,max %.4f, c_L,max %.4f'
              % (cD[win].max(), cL[win].max()))
        print('%-8s %9s %14s %9s' % ('', 'measured', 'published', 'error'))
        for (name, low, high), v in zip(RANGES, values):
            print('%-8s %9.4f %6.3f - %5.3f %+8.2f %%'
                  % (name, v, low, high, 100*error(v, low, high)))

    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('no matplotlib: no forceCoefficients.png')
        return
    fig, ax = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    ax[0].plot(t, cD, lw=0.8)
    ax[1].plot(t, cL, lw=0.8)
    for k, (name, low, high) in enumerate(RANGES[:2]):
        ax[k].axhspan(low, high, color='orange', alpha=0.4,
                      label='%s, Schäfer & Turek 1996' % name)
        ax[k].legend(loc='lower right', fontsize=8)
    ax[0].set_ylabel('$c_D$')
    ax[1].set_ylabel('$c_L$')
    ax[1].set_xlabel('t [s]')
    late = t >= 0.25*t[-1]      # the start-up's impulse off the scale
    ax[0].set_ylim(min(cD[late].min(), 3.0) - 0.1, max(cD[late].max(), 3.3) + 0.1)
    title = 'fixed cylinder, Re = 100, D/h = %.3g' % (a.D/a.dz)
    if values is not None:
        title += ': $c_{D,max}$ %.3f, $c_{L,max}$ %.3f, St %.4f' % values
    ax[0].set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.case, 'forceCoefficients.png'), dpi=120)


if __name__ == '__main__':
    main()
