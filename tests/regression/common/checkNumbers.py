#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Compare the key numbers of a run with their allowed ranges.

Usage:
    checkNumbers.py <numbers file> <ranges file>

<numbers file>: "key value" lines (as tools/leafMotion.py, depositCheck.py
write them; lines starting with # are skipped).
<ranges file>: lines "key min max" (either bound may be "-" for none);
comments after # say where each range comes from (the date, commit and
command that made a stored reference, or the analytic or published value).

Prints one line per checked number, "ok" or "FAIL: key = value, allowed
[min, max]", and exits 1 if any number is missing or out of range.
"""
import math
import sys


def read_pairs(path):
    out = {}
    with open(path) as f:
        for line in f:
            line = line.split('#', 1)[0].split()
            if len(line) >= 2:
                out[line[0]] = line[1:]
    return out


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    numbers = read_pairs(argv[1])
    ranges = read_pairs(argv[2])
    failed = 0
    for key, bounds in ranges.items():
        lo = -math.inf if bounds[0] == '-' else float(bounds[0])
        hi = math.inf if len(bounds) < 2 or bounds[1] == '-' else float(bounds[1])
        if key not in numbers:
            print('FAIL: %s missing from %s' % (key, argv[1]))
            failed += 1
            continue
        value = float(numbers[key][0])
        if not (lo <= value <= hi):      # also catches nan
            print('FAIL: %s = %.6g, allowed [%g, %g]' % (key, value, lo, hi))
            failed += 1
        else:
            print('ok:   %s = %.6g in [%g, %g]' % (key, value, lo, hi))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
