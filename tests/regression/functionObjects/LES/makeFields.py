# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Initial velocity (a sheared, vortical, noisy flow) and, for the
post-processing pass, a solid fraction field (a disc, with partly covered
cells at its edge), on the 24 x 16 mesh of the case; U3 the velocity of the
3D form (24 x 16 x 4, cyclic in z: the same flow varied along z, with a
w component)."""
import sys
import numpy as np
from regressionTools import write_field

NX, NY, DX = 24, 16, 1.0 / 16


def centres():
    i, j = np.meshgrid(np.arange(NX), np.arange(NY))
    return (i.ravel() + 0.5) * DX, (j.ravel() + 0.5) * DX


def velocity(case):
    x, y = centres()
    rng = np.random.default_rng(12345)
    u = np.sin(np.pi * y) + 0.3 * np.sin(4 * np.pi * x / 1.5) * np.sin(
        2 * np.pi * y) + 0.05 * rng.standard_normal(x.size)
    v = 0.3 * np.cos(4 * np.pi * x / 1.5) * np.sin(np.pi * y) ** 2 \
        + 0.05 * rng.standard_normal(x.size)
    U = np.stack([u, v, np.zeros_like(u)], axis=1)
    write_field(case + '/0/U', 'U', 'volVectorField', '[0 1 -1 0 0 0 0]', U,
                'left { type cyclic; } right { type cyclic; }\n'
                'walls { type noSlip; }\nfrontAndBack { type empty; }')


def velocity3D(case):
    nz = 4
    i, j, k = np.meshgrid(np.arange(NX), np.arange(NY), np.arange(nz), indexing='ij')
    # blockMesh's order: x fastest, then y, then z
    x, y, z = [(a.transpose(2, 1, 0).ravel() + 0.5) * DX for a in (i, j, k)]
    rng = np.random.default_rng(54321)
    depth = nz * DX
    u = np.sin(np.pi * y) * (1 + 0.2 * np.cos(2 * np.pi * z / depth)) \
        + 0.3 * np.sin(4 * np.pi * x / 1.5) * np.sin(2 * np.pi * y) + 0.05 * rng.standard_normal(x.size)
    v = 0.3 * np.cos(4 * np.pi * x / 1.5) * np.sin(np.pi * y) ** 2 + 0.05 * rng.standard_normal(x.size)
    w = 0.3 * np.sin(2 * np.pi * z / depth) * np.sin(np.pi * y) + 0.05 * rng.standard_normal(x.size)
    U = np.stack([u, v, w], axis=1)
    write_field(case + '/0/U', 'U', 'volVectorField', '[0 1 -1 0 0 0 0]', U,
                'left { type cyclic; } right { type cyclic; }\n'
                'walls { type noSlip; }\nfront { type cyclic; } back { type cyclic; }')


def solid(case, time):
    """Disc of radius 0.2 at (0.75, 0.5): phi from 8x8 sub-samples per cell."""
    x, y = centres()
    s = (np.arange(8) + 0.5) / 8 - 0.5
    sx, sy = np.meshgrid(s, s)
    px = x[:, None] + DX * sx.ravel()[None, :]
    py = y[:, None] + DX * sy.ravel()[None, :]
    phi = np.mean((px - 0.75) ** 2 + (py - 0.5) ** 2 < 0.2 ** 2, axis=1)
    write_field(case + '/' + time + '/alpha.solid', 'alpha.solid',
                'volScalarField', '[0 0 0 0 0 0 0]', phi,
                'left { type cyclic; } right { type cyclic; }\n'
                'walls { type zeroGradient; }\nfrontAndBack { type empty; }')


if __name__ == '__main__':
    if sys.argv[1] == 'U':
        velocity(sys.argv[2])
    elif sys.argv[1] == 'U3':
        velocity3D(sys.argv[2])
    else:
        solid(sys.argv[2], sys.argv[3])
