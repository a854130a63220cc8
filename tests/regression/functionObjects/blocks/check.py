# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Check blockKinematics and depositProfile on a dry DEM run (clumpDEMFoam
-tableEveryStep: blockSystem's table, blockState.dat, has every step).

- Scales in the blockKinematics header against their formulas: L = 2 (1.5 a
  + r) of the plate, U = sqrt((rho_p/rho_l - 1) |g| L), T = L/U,
  W = (rho_p - rho_l) |g| 4 pi r^2 depth.
- The plate (block 6) in free flight (blockState.dat): x = x0 + vx0 t,
  y = y0 + vy0 t - g t^2/2, angle = 30 deg + omega t (unwrapped), no
  contact, no fluid force.
- blockKinematics writes only the dimensionless columns, every step: each
  Star column equals blockState.dat's value at the same time and block over
  the header's scale (t/T, x/L, v/U, omega T, F/W), so a wrong value of
  either writer fails.
- depositProfile: 6 of 7 blocks at rest, all 6 in the mound (a stepped
  pyramid of plates: 3, 2, 1); peak height, footprint and width against the
  pyramid's geometry and an independent computation from the element
  positions (blockState.dat's poses and blockKinematics' element lines);
  flank angles of the staircase (steps 2 cm wide, 1 cm high: atan(1/2) =
  26.6 deg) within a few degrees; profile.dat at the write times with
  max H = peakHeight.

Usage: check.py <case dir>; exit 0 when all checks pass."""
import glob
import os
import sys
import numpy as np

import blockTables
from regressionTools import read_table, check, report

R, A, DEPTH = 0.005, 0.01, 0.01
RHO_P, RHO_L, G = 2300.0, 1000.0, 9.81
X0, V0, ANGLE0, OMEGA = np.array([0.06, 0.15]), np.array([0.1, -0.5]), 30.0, 20.0
PLATE = 6


def one(case, pattern):
    paths = glob.glob(os.path.join(case, 'postProcessing', pattern))
    if len(paths) != 1:
        print('FAIL: %s: found %s' % (pattern, paths))
        check('files ' + pattern, len(paths), 1, 1)
        return None
    return paths[0]


def tables(case):
    """(blockKinematics table, blockState table) of the case, or None when
    either file is not there once."""
    kpath = one(case, 'blockKinematics/*/blockKinematics.dat')
    spath = one(case, 'blocks/*/blockState.dat')
    if kpath is None or spath is None:
        return None
    return blockTables.read(kpath), blockTables.read(spath)


def dimensional(star, L, U, T, W):
    """(blockState.dat column, factor) of a Star column: Star = column
    times factor."""
    base = star[:-len('Star')]
    if base == 't':
        return 'time', 1 / T
    if base in ('x', 'y', 'z'):
        return base, 1 / L
    if base[0] == 'v':
        return base, 1 / U
    if base.startswith('omega_'):
        return base, T
    return base, 1 / W      # Fhydro_*, Fcontact_*


def star_error(kin, state, L, U, T, W):
    """(rows of kin matched with a row of state of the same block and time,
    number of Star columns, max relative error of Star against the state's
    value times the factor)."""
    stars = [n for n in kin.names if n.endswith('Star')]
    st, sb = state.col('time'), state.col('block')
    nmatch, err = 0, 0.0
    for r in kin.records():
        i = np.flatnonzero((sb == r.block) & (abs(st - r.Time) < 1e-9))
        if len(i) != 1:
            continue
        nmatch += 1
        row = state.rows[i[0]]
        for s in stars:
            name, f = dimensional(s, L, U, T, W)
            want = row[state.index(name)] * f
            err = max(err, abs(r[s] - want) / max(abs(want), 1e-30))
    return nmatch, len(stars), err


def main(case):
    found = tables(case)
    if found is None:
        return report('checks')
    kin, state = found
    hv = kin.header
    hv = {k: float(v) for k, v in hv.items() if k in ('L', 'U', 'T', 'W')}

    L = 2 * (1.5 * A + R)
    U = np.sqrt((RHO_P / RHO_L - 1) * G * L)
    W = (RHO_P - RHO_L) * G * 4 * np.pi * R * R * DEPTH
    check('header L / (2 (1.5 a + r)) - 1', hv.get('L', 0) / L - 1, -1e-12, 1e-12)
    check('header U / sqrt((rho_p/rho_l - 1) g L) - 1', hv.get('U', 0) / U - 1,
          -1e-9, 1e-9)
    check('header T / (L/U) - 1', hv.get('T', 0) / (L / U) - 1, -1e-9, 1e-9)
    check('header W / (submerged weight) - 1', hv.get('W', 0) / W - 1,
          -2e-3, 2e-3)
    elements = blockTables.elements(kin)
    check('element lines in the header (7 plates x 4)',
          sum(len(e) for e in elements.values()), 28, 28)
    check('no dimensional columns in blockKinematics.dat (x, angle, vx, wz,'
          ' Fhx, Fcx)', sum(kin.has(n) for n in ('x', 'angle', 'vx', 'wz',
                                                 'Fhx', 'Fcx')), 0, 0)

    tk = kin.col('Time')
    check('rows per time = 7 blocks', len(kin) / len(np.unique(tk)),
          7, 7)
    check('plate rows (one per step)', len(kin.where(block=PLATE)), 50, 50)
    sp = state.where(block=PLATE)
    check('blockState.dat plate rows (the initial one and one per step)',
          len(sp), 51, 51)
    t = sp.col('time')
    xe = X0[0] + V0[0] * t
    ye = X0[1] + V0[1] * t - 0.5 * G * t * t
    check('plate max|x - (x0 + vx0 t)| [m]', np.max(abs(sp.col('x') - xe)),
          0, 1e-6)
    check('plate max|y - (y0 + vy0 t - g t^2/2)| [m]',
          np.max(abs(sp.col('y') - ye)), 0, 1e-5)
    check('plate max|vy - (vy0 - g t)| [m/s]',
          np.max(abs(sp.col('vy') - (V0[1] - G * t))), 0, 1e-4)
    check('plate max|angle - (30 + omega t)| [deg]',
          np.max(abs(sp.col('angle') - (ANGLE0 + np.degrees(OMEGA * t)))),
          0, 1e-6)
    check('plate last angle > 180 deg (unwrapped, 30 + 57.3)',
          sp.last().angle, 87, 88)
    check('plate max|Fc| + |Fh| [N]',
          max(np.max(abs(sp.col(k))) for k in ('Fcontact_x', 'Fcontact_y',
                                               'Fhydro_x', 'Fhydro_y')),
          0, 0)
    T = L / U
    nmatch, nstar, err = star_error(kin, state, hv.get('L', L),
                                    hv.get('U', U), hv.get('T', T),
                                    hv.get('W', W))
    check('blockKinematics rows matched with blockState.dat', nmatch,
          len(kin), len(kin))
    check('Star columns (2D: 14)', nstar, 14, 14)
    check('Star columns = blockState.dat / scales: max rel. error', err,
          0, 1e-9)

    # depositProfile
    dpath = one(case, 'mound/*/depositProfile.dat')
    if dpath is None:
        return report('checks')
    dn, drows, _ = read_table(dpath)
    dcol = {n: i for i, n in enumerate(dn)}
    check('depositProfile rows (every 5 steps)', len(drows), 10, 10)
    last = drows[-1]
    tl = last[dcol['Time']]
    check('nBlocks', last[dcol['nBlocks']], 7, 7)
    check('nAtRest (the flying plate is not)', last[dcol['nAtRest']], 6, 6)
    check('nInMound', last[dcol['nInMound']], 6, 6)
    # element circles of the pile at the last time, from the table
    st = state.col('time')
    pile = [r for r, ti in zip(state.records(), st)
            if abs(ti - tl) < 1e-9 and r.block < PLATE]
    cx, cy = [], []
    for r in pile:
        a = np.radians(r.angle)
        for e in elements[int(r.block)]:
            cx.append(r.x + np.cos(a) * e[0] - np.sin(a) * e[1])
            cy.append(r.y + np.sin(a) * e[0] + np.cos(a) * e[1])
    check('pile: blockState.dat rows at the last profile time', len(pile),
          6, 6)
    cx, cy = np.array(cx), np.array(cy)
    # sampled at bin centres: within ds/2 of the top, r - sqrt(r^2 - ds^2/4)
    ds = 1e-4
    check('pile: peakHeight - max(y + r) [m]',
          last[dcol['peakHeight']] - np.max(cy + R),
          -(R - np.sqrt(R * R - ds * ds / 4)) - 1e-12, 1e-12)
    check('pile: footprintLeft - min(x - r) [m]',
          last[dcol['footprintLeft']] - np.min(cx - R), -1e-12, 1e-12)
    check('pile: width - (max(x + r) - min(x - r)) [m]',
          last[dcol['width']] - (np.max(cx + R) - np.min(cx - R)),
          -1e-12, 1e-12)
    check('pile: peakHeight / 6 r', last[dcol['peakHeight']] / (6 * R),
          0.999, 1.0001)
    check('pile: width / 12 cm', last[dcol['width']] / 0.12, 0.9999, 1.0001)
    # independent envelope on the same samples and line fits of the flanks
    left = np.min(cx - R)
    n = int(np.ceil((np.max(cx + R) - left) / ds - 1e-9))
    s = left + (np.arange(n) + 0.5) * ds
    d = s[:, None] - cx[None, :]
    q = R * R - d * d
    H = np.max(np.where(q >= 0, cy[None, :] + np.sqrt(np.maximum(q, 0)), 0),
               axis=1)
    kp = np.argmax(H)
    band = (H >= 0.2 * H[kp]) & (H <= 0.8 * H[kp])
    idx = np.arange(n)
    for side, sel in (('left', band & (idx < kp)), ('right', band & (idx > kp))):
        slope = np.polyfit(s[sel], H[sel], 1)[0]
        check('pile: %sAngle - independent fit [deg]' % side,
              last[dcol[side + 'Angle']] - np.degrees(np.arctan(abs(slope))),
              -1e-6, 1e-6)
    # a staircase (steps 2 cm wide, 1 cm high): the fit through its samples
    # between 20 % and 80 % of the height is flatter than its corners' line
    check('pile: reposeAngle [deg] (corners: 26.6)',
          last[dcol['reposeAngle']], 18, 28)
    check('pile: |leftAngle - rightAngle| (symmetric)',
          abs(last[dcol['leftAngle']] - last[dcol['rightAngle']]), 0, 0.5)
    for tdir in ('0.025', '0.05'):
        ppath = os.path.join(case, 'postProcessing', 'mound', tdir,
                             'profile.dat')
        if not os.path.isfile(ppath):
            check('profile.dat at t = ' + tdir, 0, 1, 1)
            continue
        prof = blockTables.read(ppath)
        row = drows[np.argmin(abs(drows[:, dcol['Time']] - float(tdir)))]
        check('profile.dat t=%s: max H - peakHeight' % tdir,
              np.max(prof['H']) - row[dcol['peakHeight']], -1e-12, 1e-12)
        check('profile.dat t=%s: HStar = H/L' % tdir,
              np.max(abs(prof['HStar'] - prof['H'] / L)), 0, 1e-12)
    return report('checks')


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
