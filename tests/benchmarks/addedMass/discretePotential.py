#!/usr/bin/env python3
"""The flow step's own answer to the added-mass case, without the solver.

At t = 0+ the one-fluid step of blockSettlingFoam solves a potential problem:
from rest, with the mixture density rho = phi rho_s + (1 - phi) rho_f of the
disk's exact cell fractions, the face accelerations are

    a_f = -(1/rho)_f (snGrad p_rgh + (g.h)_f snGrad rho)
        = -(1/rho)_f snGrad p + (1/rho)_f rho_f g.n_f      (linear face means)

and div a = 0 (pEqn.H with rAUf = interpolate(rAU), gravity face based).
This script solves that linear problem on the benchmark's uniform box
(B d wide, closed, d/N cells, the disk at the centre) with scipy and reports,
over the inviscid a0 = (rho_s - rho_f) g / (rho_s + rho_f):

  core    the mean acceleration of the cells the disk covers fully
  w-mean  the solid-mass-weighted mean (weights phi rho_s V) over the covered
          cells: what hydrodynamicForce gives the block from one flow step

with the cell accelerations reconstructed as the solver does,
a_c = (1/rho)_c <rho_f a_f> (faceReconstruct of the face force densities).

It isolates the flow step from the rigid overwrite: the solver's first step,
before the overwrite, gives the same numbers (d/8, ratio 0.5: w-mean 0.929,
core 1.046; tests/benchmarks/NOTES.md, fourteenth session).

    python3 discretePotential.py [-res "8 16 32"] [-ratio 0.5] [-box 20]
"""
import argparse

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spl


def fractions(n, h, r, nSub=16):
    """Covered fraction of each cell of an n x n box centred on the disk."""
    x = (np.arange(n) + 0.5)*h - n*h/2
    X, Y = np.meshgrid(x, x, indexing='ij')
    s = (np.arange(nSub) + 0.5)/nSub*h - h/2
    phi = np.zeros((n, n))
    for a in s:
        for b in s:
            phi += (X + a)**2 + (Y + b)**2 < r*r
    return phi/nSub**2


def solve(N, ratio, box):
    d = 1.0
    h = d/N
    n = int(round(box*N))
    phi = fractions(n, h, d/2)
    rho = ratio*phi + (1 - phi)
    sig = 1/rho
    g = -1.0                        # gravity along -y; a0 scales with it
    idx = np.arange(n*n).reshape(n, n)

    rows, cols, vals = [], [], []
    rhs = np.zeros(n*n)
    faces = []
    for axis in (0, 1):
        sl_a = (slice(None, -1), slice(None)) if axis == 0 else (slice(None), slice(None, -1))
        sl_b = (slice(1, None), slice(None)) if axis == 0 else (slice(None), slice(1, None))
        sf = 0.5*(sig[sl_a] + sig[sl_b])
        rf = 0.5*(rho[sl_a] + rho[sl_b])
        gn = g if axis == 1 else 0.0
        ia, ib = idx[sl_a].ravel(), idx[sl_b].ravel()
        c = (sf/h).ravel()
        # out-flux of a: sf (p_a - p_b)/h + sf rf gn; sum of out-fluxes = 0
        rows += [ia, ia, ib, ib]
        cols += [ia, ib, ib, ia]
        vals += [c, -c, c, -c]
        src = (sf*rf*gn).ravel()
        np.add.at(rhs, ia, -src)
        np.add.at(rhs, ib, src)
        faces.append((sl_a, sl_b, sf, rf, gn))
    A = sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(n*n, n*n)).tolil()
    A[0, :] = 0
    A[0, 0] = 1
    rhs[0] = 0
    p = spl.spsolve(A.tocsr(), rhs).reshape(n, n)

    # y faces: the face force densities that faceReconstruct takes
    sl_a, sl_b, sf, rf, gn = faces[1]
    fy = -(p[sl_b] - p[sl_a])/h + rf*gn        # face force density
    ay = np.zeros((n, n))
    ay[:, 1:-1] = sig[:, 1:-1]*0.5*(fy[:, :-1] + fy[:, 1:])
    a0 = (ratio - 1)/(ratio + 1)*g
    core = phi > 1 - 1e-9
    w = phi*ratio
    return ay[core].mean()/a0, (w*ay).sum()/w.sum()/a0, int(core.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('-res', default='8 16 32')
    ap.add_argument('-ratio', type=float, default=0.5)
    ap.add_argument('-box', type=float, default=20)
    a = ap.parse_args()
    print('| d/h | core a/a0 | solid-weighted a/a0 | fully covered cells |')
    print('|---|---|---|---|')
    for N in map(int, a.res.split()):
        core, wmean, nCore = solve(N, a.ratio, a.box)
        print('| %d | %.4f | %.4f | %d |' % (N, core, wmean, nCore))


if __name__ == '__main__':
    main()
