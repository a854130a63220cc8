#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Key numbers of a single-block settling run (leaf motion and spectrum).

Usage:
    leafMotion.py <case> [--block B] [--out FILE]

Reads blockSystem's table <case>/postProcessing/blocks/*/blockState.dat (the
block's angle, position, velocity and contact force every step), the scales
L, U, T from the header of the blockKinematics table
(<case>/postProcessing/blockKinematics/*/blockKinematics.dat) and, when
present, <case>/postProcessing/strainRate/*/strainRateStatistics.dat, and
prints (and writes to FILE, default <case>/leafMotion.dat) one "key value"
line each:

    tiltReversals      sign changes of the tilt angle during the free fall
    lateralReversals   sign changes of the lateral velocity vx
    periodStar         mean period of the tilt oscillation, t/T units
                       (2 x mean time between tilt reversals)
    descentStar        mean descent speed -vy/U over the free fall
    fallStar           depth fallen in the free fall, in L
    highFrequencyShare share of the spectral power of the domain-averaged
                       |S| above f T = 1 (Hann-windowed periodogram of the
                       free-fall record, mean removed)
    meanNutStar        time mean over the free fall of the fluid-averaged SGS
                       viscosity, over U L (0 for a laminar run; Cs^2 for
                       the Smagorinsky model)

"Free fall" is from the start to the first instant with a contact force
(the block touches the bed) or the end of the record. A reversal counts when
the signal, having been beyond +threshold, goes beyond -threshold (or the
reverse): the threshold is 2 degrees for the tilt and 0.005 U for vx, so that
noise about zero is not counted.
"""
import argparse
import os
import sys

import numpy as np

import blockTables


def joined(case, name, filename):
    """(header, names, rows) of a function object's table over all start
    times of the case (tools/blockTables.py), or None."""
    try:
        t = blockTables.series(os.path.join(case, 'postProcessing', name),
                               filename)
    except blockTables.MissingData:
        return None
    if not len(t):
        return None
    return t.header, t.names, t.array()


def reversals(signal, threshold):
    """Number of swings from beyond +threshold to beyond -threshold."""
    state, count, times = 0, 0, []
    for i, s in enumerate(signal):
        new = 1 if s > threshold else (-1 if s < -threshold else 0)
        if new != 0 and new != state:
            if state != 0:
                count += 1
                times.append(i)
            state = new
    return count, times


def high_frequency_share(t, s, fcut):
    """Share of the periodogram power above fcut (mean removed, Hann)."""
    if len(t) < 16:
        return float('nan')
    dt = np.median(np.diff(t))
    tu = np.arange(t[0], t[-1], dt)
    su = np.interp(tu, t, s)
    su = (su - su.mean())*np.hanning(len(su))
    power = np.abs(np.fft.rfft(su))**2
    f = np.fft.rfftfreq(len(su), dt)
    total = power[1:].sum()
    if total <= 0:
        return float('nan')
    return power[f > fcut].sum()/total


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('case')
    p.add_argument('--block', type=int, default=0)
    p.add_argument('--out', default=None)
    args = p.parse_args(argv)

    try:
        state = blockTables.blockState(args.case)
        header = blockTables.blockKinematics(args.case).header
    except blockTables.MissingData as e:
        raise SystemExit('leafMotion: %s' % e)
    if not state.has('angle'):
        raise SystemExit('leafMotion: column angle missing (2D run needed)')
    L, U, T = (float(header[k]) for k in ('L', 'U', 'T'))
    block = state.where(block=args.block)
    col = {n: i for i, n in enumerate(block.names)}
    rows = block.array()
    if len(rows):
        # the rows of the steps: the initial state at the start time is out
        rows = rows[rows[:, col['time']] > rows[0, col['time']]]

    contact = np.hypot(rows[:, col['Fcontact_x']],
                       rows[:, col['Fcontact_y']]) > 0
    end = int(np.argmax(contact)) if contact.any() else len(rows)
    free = rows[:end]
    if len(free) < 2:
        raise SystemExit('leafMotion: no free fall in the record')

    t = free[:, col['time']]
    nTilt, iTilt = reversals(free[:, col['angle']], 2.0)
    nLat, _ = reversals(free[:, col['vx']], 0.005*U)
    if len(iTilt) >= 2:
        period = 2*np.mean(np.diff(t[iTilt]))/T
    else:
        period = float('nan')
    descent = -np.mean(free[:, col['vy']])/U
    fall = (free[0, col['y']] - free[-1, col['y']])/L

    share = float('nan')
    nutStar = float('nan')
    srs = joined(args.case, 'strainRate', 'strainRateStatistics.dat')
    if srs is not None:
        _, sn, sd = srs
        sc = {n: i for i, n in enumerate(sn)}
        ts = sd[:, sc['Time']]
        # up to the free fall's last step (its time written with fewer
        # digits there: within half a step)
        keep = ts <= t[-1] + 0.5*np.min(np.diff(t))
        key = next((n for n in sn if n.lower().startswith('mean(mags')
                    or n.lower() == 'mags'), None)
        if key is not None:
            share = high_frequency_share(ts[keep], sd[keep, sc[key]], 1.0/T)
        if 'mean(nut)' in sc and keep.sum() > 1:
            nut = sd[keep, sc['mean(nut)']]
            nutStar = np.trapz(nut, ts[keep])/(ts[keep][-1] - ts[keep][0])/(U*L)

    out = args.out or os.path.join(args.case, 'leafMotion.dat')
    lines = [
        ('tiltReversals', nTilt), ('lateralReversals', nLat),
        ('periodStar', period), ('descentStar', descent),
        ('fallStar', fall), ('highFrequencyShare', share),
        ('meanNutStar', nutStar),
        ('freeFallEnd', t[-1]),
    ]
    with open(out, 'w') as f:
        f.write('# leafMotion.py %s (block %d): L = %g m, U = %g m/s, '
                'T = %g s\n' % (args.case, args.block, L, U, T))
        for k, v in lines:
            f.write('%-20s %s\n' % (k, v))
    for k, v in lines:
        print('%-20s %s' % (k, v))
    return 0


if __name__ == '__main__':
    sys.exit(main())
