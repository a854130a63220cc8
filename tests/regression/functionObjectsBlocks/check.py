"""Check blockKinematics and depositProfile on a dry DEM run (clumpDEMFoam).

- Scales in the blockKinematics header against their formulas: L = 2 (1.5 a
  + r) of the plate, U = sqrt((rho_p/rho_l - 1) |g| L), T = L/U,
  W = (rho_p - rho_l) |g| 4 pi r^2 depth.
- The plate (block 10) in free flight: x = x0 + vx0 t, y = y0 + vy0 t - g t^2/2,
  angle = 30 deg + omega t (unwrapped), no contact, no fluid force; the
  dimensionless columns are the dimensional ones over the scales.
- Positions and angles equal blockSystem's own table (blockState.dat) at the
  times both have.
- depositProfile: 10 of 11 blocks at rest, all 10 in the mound; peak height,
  footprint and width against an independent computation from the positions
  in blockKinematics.dat; flank angles near the 60 degrees of the packing;
  profile.dat at the write times with max H = peakHeight.

Usage: check.py <case dir>; exit 0 when all checks pass."""
import glob
import os
import sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'functionObjectsLES'))
from regressionTools import read_table, check, report   # noqa: E402

R, A, DEPTH = 0.005, 0.01, 0.01
RHO_P, RHO_L, G = 2300.0, 1000.0, 9.81
X0, V0, ANGLE0, OMEGA = np.array([0.06, 0.15]), np.array([0.1, -0.5]), 30.0, 20.0
PLATE = 10


def one(case, pattern):
    paths = glob.glob(os.path.join(case, 'postProcessing', pattern))
    if len(paths) != 1:
        print('FAIL: %s: found %s' % (pattern, paths))
        check('files ' + pattern, len(paths), 1, 1)
        return None
    return paths[0]


def header_values(lines):
    out = {}
    for h in lines:
        if ':' in h:
            k, _, v = h.partition(':')
            try:
                out[k.strip()] = float(v)
            except ValueError:
                pass
    return out


def main(case):
    path = one(case, 'blockKinematics/*/blockKinematics.dat')
    if path is None:
        return report('checks')
    names, rows, head = read_table(path)
    hv = header_values(head)
    col = {n: i for i, n in enumerate(names)}

    L = 2 * (1.5 * A + R)
    U = np.sqrt((RHO_P / RHO_L - 1) * G * L)
    W = (RHO_P - RHO_L) * G * 4 * np.pi * R * R * DEPTH
    check('header L / (2 (1.5 a + r)) - 1', hv.get('L', 0) / L - 1, -1e-12, 1e-12)
    check('header U / sqrt((rho_p/rho_l - 1) g L) - 1', hv.get('U', 0) / U - 1,
          -1e-9, 1e-9)
    check('header T / (L/U) - 1', hv.get('T', 0) / (L / U) - 1, -1e-9, 1e-9)
    check('header W / (submerged weight) - 1', hv.get('W', 0) / W - 1,
          -2e-3, 2e-3)
    elements = [h for h in head if h.startswith('element ')]
    check('element lines in the header (10 discs + 4)', len(elements), 14, 14)

    b = rows[:, col['block']]
    check('rows per time = 11 blocks', len(rows) / len(np.unique(rows[:, 0])),
          11, 11)
    p = rows[b == PLATE]
    t = p[:, 0]
    check('plate rows (one per step)', len(p), 50, 50)
    xe = X0[0] + V0[0] * t
    ye = X0[1] + V0[1] * t - 0.5 * G * t * t
    check('plate max|x - (x0 + vx0 t)| [m]', np.max(abs(p[:, col['x']] - xe)),
          0, 1e-6)
    check('plate max|y - (y0 + vy0 t - g t^2/2)| [m]',
          np.max(abs(p[:, col['y']] - ye)), 0, 1e-5)
    check('plate max|vy - (vy0 - g t)| [m/s]',
          np.max(abs(p[:, col['vy']] - (V0[1] - G * t))), 0, 1e-4)
    check('plate max|angle - (30 + omega t)| [deg]',
          np.max(abs(p[:, col['angle']] - (ANGLE0 + np.degrees(OMEGA * t)))),
          0, 1e-6)
    check('plate last angle > 180 deg (unwrapped, 30 + 57.3)',
          p[-1, col['angle']], 87, 88)
    check('plate max|Fc| + |Fh| [N]',
          np.max(abs(p[:, [col[k] for k in ('Fcx', 'Fcy', 'Fhx', 'Fhy')]])),
          0, 0)
    T = L / U
    star = [('tStar', 'Time', 1 / T), ('xStar', 'x', 1 / L),
            ('yStar', 'y', 1 / L), ('vyStar', 'vy', 1 / U),
            ('wzStar', 'wz', T)]
    err = max(np.max(abs(rows[:, col[s]] - rows[:, col[d]] * f)
                     / np.maximum(abs(rows[:, col[d]] * f), 1e-30))
              for s, d, f in star)
    check('dimensionless columns: max rel. error', err, 0, 1e-9)

    # blockSystem's own table
    bpath = one(case, 'blocks/*/blockState.dat')
    if bpath is not None:
        bs = np.loadtxt(bpath, comments='#', ndmin=2)
        nmatch, dx, da = 0, 0.0, 0.0
        for r in bs:
            m = rows[(abs(rows[:, 0] - r[0]) < 1e-12) & (b == r[1])]
            if len(m):
                nmatch += 1
                dx = max(dx, np.max(abs(m[0, col['x']:col['x'] + 2] - r[2:4])))
                da = max(da, abs(((m[0, col['angle']] - r[5]) + 180) % 360 - 180))
        check('rows matched with blockState.dat', nmatch, 11, len(bs))
        check('max|x - blockState x| [m]', dx, 0, 1e-9)
        check('max|angle - blockState angle| (mod 360) [deg]', da, 0, 1e-6)

    # depositProfile
    dpath = one(case, 'mound/*/depositProfile.dat')
    if dpath is None:
        return report('checks')
    dn, drows, _ = read_table(dpath)
    dcol = {n: i for i, n in enumerate(dn)}
    check('depositProfile rows (every 5 steps)', len(drows), 10, 10)
    last = drows[-1]
    tl = last[0]
    check('nBlocks', last[dcol['nBlocks']], 11, 11)
    check('nAtRest (the plate flies)', last[dcol['nAtRest']], 10, 10)
    check('nInMound', last[dcol['nInMound']], 10, 10)
    pile = rows[(abs(rows[:, 0] - tl) < 1e-12) & (b < PLATE)]
    x, y = pile[:, col['x']], pile[:, col['y']]
    check('pile peak: peakHeight - max(y + r) [m]',
          last[dcol['peakHeight']] - np.max(y + R), -2e-6, 1e-12)
    check('pile footprintLeft - min(x - r) [m]',
          last[dcol['footprintLeft']] - np.min(x - R), -1e-12, 1e-12)
    check('pile width - (max(x + r) - min(x - r)) [m]',
          last[dcol['width']] - (np.max(x + R) - np.min(x - R)), -1e-12, 1e-12)
    check('pile peak height / (2 r + 3 sqrt(3) r)',
          last[dcol['peakHeight']] / (2 * R + 3 * np.sqrt(3) * R), 0.99, 1.001)
    for k in ('leftAngle', 'rightAngle', 'reposeAngle'):
        check('pile %s [deg]' % k, last[dcol[k]], 55, 65)
    for tdir in ('0.025', '0.05'):
        ppath = os.path.join(case, 'postProcessing', 'mound', tdir,
                             'profile.dat')
        if not os.path.isfile(ppath):
            check('profile.dat at t = ' + tdir, 0, 1, 1)
            continue
        prof = np.loadtxt(ppath, comments='#', ndmin=2)
        row = drows[np.argmin(abs(drows[:, 0] - float(tdir)))]
        check('profile.dat t=%s: max H - peakHeight' % tdir,
              np.max(prof[:, 1]) - row[dcol['peakHeight']], -1e-12, 1e-12)
        check('profile.dat t=%s: HStar = H/L' % tdir,
              np.max(abs(prof[:, 3] - prof[:, 1] / L)), 0, 1e-12)
    return report('checks')


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
