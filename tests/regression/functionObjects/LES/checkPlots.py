# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Check tools/plotBlockSettling.py: its Welch spectrum finds the frequency
and the power of a known sinusoid, and it makes readable PNGs of the
LES figures (spectrum, pksgs, nearbed) from the case's tables.

Usage: checkPlots.py <case dir> (tools/ on PYTHONPATH); exit 0 when all checks pass."""
import os
import subprocess
import sys
import numpy as np

import plotBlockSettling as pbs
from regressionTools import check, report

case = sys.argv[1]
tools = os.path.dirname(os.path.abspath(pbs.__file__))

# Sinusoid of amplitude a at f0 plus a mean: PSD peak at f0, and the
# integral of the PSD = variance a^2/2 (Parseval, Hann window normalised)
dt, f0, a = 0.01, 3.7, 0.5
t = np.arange(0, 40, dt)
f, p, n = pbs.welch(t, 2.0 + a * np.sin(2 * np.pi * f0 * t), 4)
df = f[1] - f[0]
check('welch: peak frequency - f0 [bins]', (f[np.argmax(p)] - f0) / df,
      -1, 1)
check('welch: integral of PSD / variance', np.sum(p) * df / (a * a / 2),
      0.97, 1.03)
check('welch: windows', n, 4, 10)

out = os.path.join(case, 'plots')
rc = subprocess.call([sys.executable, os.path.join(tools,
                      'plotBlockSettling.py'), case, case, '--label',
                      'run,copy', '--what', 'spectrum,pksgs,nearbed',
                      '--out', out, '--L', '0.1', '--U', '0.5'])
check('plotBlockSettling.py exit status', rc, 0, 0)
for name in ('spectrum', 'pksgs', 'nearbed'):
    path = os.path.join(out, name + '.png')
    size = os.path.getsize(path) if os.path.isfile(path) else 0
    check(name + '.png size [bytes]', size, 10000, 1e7)

sys.exit(report('plot checks'))
