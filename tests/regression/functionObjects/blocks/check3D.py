# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Check blockKinematics in 3D (clumpDEMFoam -tableEveryStep on a 3D box): a
plate of 4 spheres in free flight, tilted 30 deg about x and spinning about
x (a principal axis, so omega is constant):
    x = x0 + v0 t + g t^2/2,  q = (cos(th/2), sin(th/2), 0, 0),
    th = 30 deg + omega t
in blockSystem's table (blockState.dat); the blockKinematics header's scales
use the sphere union's volume, W = (rho_p - rho_l) |g| 4 (4/3 pi r^3), and
its Star columns (omega_xStar omega_yStar omega_zStar in 3D) are blockState.dat's values
over the scales.  Then the tilt figure of tools/plotBlockSettling.py (3D
tilt = 2 acos|qw|) must equal th.

Usage: check3D.py <case dir> (tools/ on PYTHONPATH); exit 0 when all checks pass."""
import os
import sys
import numpy as np

from regressionTools import check, report
import plotBlockSettling as pbs
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check as base                     # this folder's check.py  # noqa: E402

R, A = 0.005, 0.01
RHO_P, RHO_L, G = 2300.0, 1000.0, 9.81
X0, V0 = np.array([0, 0.15, 0]), np.array([0.1, -0.5, 0.2])
TH0, OMEGA = np.radians(30), 20.0

case = sys.argv[1]
found = base.tables(case)
check('blockKinematics.dat and blockState.dat files', found is not None, 1, 1)
if found is None:
    sys.exit(report('3D checks'))
kin, state = found
hv = {k: float(v) for k, v in kin.header.items()
      if k in ('nDim', 'L', 'U', 'T', 'W')}

check('header nDim', hv.get('nDim', 0), 3, 3)
for k in ('omega_xStar', 'omega_yStar', 'omega_zStar'):
    check('blockKinematics column %s present' % k, float(kin.has(k)), 1, 1)
for k in ('qw', 'qx', 'qy', 'qz'):
    check('blockState.dat column %s present' % k, float(state.has(k)), 1, 1)
L = 2 * (1.5 * A + R)
U = np.sqrt((RHO_P / RHO_L - 1) * G * L)
W = (RHO_P - RHO_L) * G * 4 * 4 / 3 * np.pi * R ** 3
T = L / U
check('header L / (2 (1.5 a + r)) - 1', hv.get('L', 0) / L - 1, -1e-12, 1e-12)
check('header U / sqrt((rho_p/rho_l - 1) g L) - 1', hv.get('U', 0) / U - 1,
      -1e-9, 1e-9)
check('header W / (submerged weight of 4 spheres) - 1',
      hv.get('W', 0) / W - 1, -2e-3, 2e-3)

check('rows (one per step)', len(kin), 50, 50)
names, rows = state.names, state.array()
col = {n: i for i, n in enumerate(names)}
t = rows[:, col['time']]
check('blockState.dat rows (the initial one and one per step)', len(rows),
      51, 51)
gvec = np.array([0, -G, 0])
xe = X0[None, :] + V0[None, :] * t[:, None] + 0.5 * gvec[None, :] * t[:, None] ** 2
x = rows[:, [col['x'], col['y'], col['z']]]
check('max|x - (x0 + v0 t + g t^2/2)| [m]', np.max(abs(x - xe)), 0, 1e-5)
th = TH0 + OMEGA * t
q = rows[:, [col['qw'], col['qx'], col['qy'], col['qz']]]
sign = np.sign(q[:, 0])[:, None]           # q and -q are the same rotation
qe = np.stack([np.cos(th / 2), np.sin(th / 2), 0 * t, 0 * t], axis=1)
check('max|q - (cos th/2, sin th/2, 0, 0)|', np.max(abs(sign * q - qe)),
      0, 1e-9)
check('max||q| - 1|', np.max(abs(np.linalg.norm(q, axis=1) - 1)), 0, 1e-12)
check('max|wx - omega| [1/s]', np.max(abs(rows[:, col['omega_x']] - OMEGA)),
      0, 1e-9)
nmatch, nstar, err = base.star_error(kin, state, hv.get('L', L),
                                     hv.get('U', U), hv.get('T', T),
                                     hv.get('W', W))
check('blockKinematics rows matched with blockState.dat', nmatch, 50, 50)
check('Star columns (3D: 16)', nstar, 16, 16)
check('Star columns = blockState.dat / scales: max rel. error', err, 0, 1e-9)

# The orientation columns of blockKinematics (3D): the quaternion as in
# blockState.dat, and z-y'-x'' angles with R = Rz(yaw) Ry(pitch) Rx(roll):
# about x only, so yaw = pitch = 0 and roll = th (wrapped to +-180 deg)
kn = {n: i for i, n in enumerate(kin.names)}
ka = kin.array()
for k in ('qw', 'qx', 'qy', 'qz', 'yaw', 'pitch', 'roll'):
    check('blockKinematics column %s present' % k, float(k in kn), 1, 1)
if all(k in kn for k in ('qw', 'yaw', 'pitch', 'roll')):
    tk = ka[:, kn['Time']]
    thk = TH0 + OMEGA * tk
    qk = ka[:, [kn['qw'], kn['qx'], kn['qy'], kn['qz']]]
    sk = np.sign(qk[:, 0])[:, None]
    qek = np.stack([np.cos(thk / 2), np.sin(thk / 2), 0 * tk, 0 * tk], axis=1)
    check('blockKinematics max|q - (cos th/2, sin th/2, 0, 0)|',
          np.max(abs(sk * qk - qek)), 0, 1e-9)
    wrap = (np.degrees(thk) + 180) % 360 - 180
    check('roll - th [deg] (wrapped)', np.max(abs(ka[:, kn['roll']] - wrap)), 0, 1e-6)
    check('|yaw| + |pitch| [deg]',
          np.max(abs(ka[:, kn['yaw']]) + abs(ka[:, kn['pitch']])), 0, 1e-6)

    def euler(yaw, pitch, roll):
        c, s_ = np.cos, np.sin
        z, y, x = np.radians([yaw, pitch, roll])
        Rz = np.array([[c(z), -s_(z), 0], [s_(z), c(z), 0], [0, 0, 1]])
        Ry = np.array([[c(y), 0, s_(y)], [0, 1, 0], [-s_(y), 0, c(y)]])
        Rx = np.array([[1, 0, 0], [0, c(x), -s_(x)], [0, s_(x), c(x)]])
        return Rz @ Ry @ Rx

    def fromQ(q):
        w, x, y, z = q
        return np.array([
            [1 - 2*(y*y + z*z), 2*(x*y - w*z), 2*(x*z + w*y)],
            [2*(x*y + w*z), 1 - 2*(x*x + z*z), 2*(y*z - w*x)],
            [2*(x*z - w*y), 2*(y*z + w*x), 1 - 2*(x*x + y*y)]])

    # An independent round trip on a general rotation as well: the
    # formulas of blockKinematics.C applied to a quaternion with all parts
    qg = np.array([0.7, 0.3, -0.5, 0.4]) / np.linalg.norm([0.7, 0.3, -0.5, 0.4])
    w, x, y, z = qg
    yaw = np.degrees(np.arctan2(2*(w*z + x*y), 1 - 2*(y*y + z*z)))
    pitch = np.degrees(np.arcsin(np.clip(2*(w*y - z*x), -1, 1)))
    roll = np.degrees(np.arctan2(2*(w*x + y*z), 1 - 2*(x*x + y*y)))
    check('Rz Ry Rx of the angles = R(q), general rotation',
          np.max(abs(euler(yaw, pitch, roll) - fromQ(qg))), 0, 1e-12)
    err = max(np.max(abs(euler(ka[i, kn['yaw']], ka[i, kn['pitch']], ka[i, kn['roll']])
                         - fromQ(qk[i]))) for i in range(len(ka)))
    check('Rz Ry Rx of the written angles = R(q), every row', err, 0, 1e-9)

tilt = pbs.tilt(names, rows)
check('plot tool 3D tilt - th [deg]', np.max(abs(tilt - np.degrees(th))),
      0, 1e-6)
sys.exit(report('3D checks'))
