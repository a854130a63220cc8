# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Copy standard input to a log file with a wall-clock stamp line
"#wall <seconds>" before every "Time = " line and "#wall <seconds> end" at
the end (common/benchFunctions, benchRun).

Usage: CMD | wallStamp.py LOG"""
import sys
import time

out = open(sys.argv[1], "w")
t0 = time.monotonic()
for line in sys.stdin:
    if line.startswith("Time = "):
        out.write("#wall %.6f\n" % (time.monotonic() - t0))
    out.write(line)
out.write("#wall %.6f end\n" % (time.monotonic() - t0))
