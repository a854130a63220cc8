# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The LES against no SGS model: the ratio of their high-frequency shares
of the strain-rate spectrum (the "highFrequencyShare" of
tools/leafMotion.py's key-value files).

Usage: highFrequencyRatio.py LES/leafMotion.dat laminar/leafMotion.dat
prints "highFrequencyRatio <value>"."""
import sys


def share(p):
    for line in open(p):
        if line.startswith('highFrequencyShare'):
            return float(line.split()[1])


print('highFrequencyRatio %.6g' % (share(sys.argv[1])/share(sys.argv[2])))
