# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""settlingDisk/restart (run from the restarted case; ../continuous the
continuous run):

    check.py restart   the restarted disk ends where the continuous one did
    check.py cut T     ../joined: the continuous run's block table cut at T
                       (a run stopped after its last written time) and the
                       restart's table from 0.05 s
    check.py joined    terminalVelocity.py's series of ../joined equals the
                       continuous run's (../joined/joined.dat, single.dat)
"""
import os
import shutil
import sys

import blockTables
import checks


def restart():
    a = checks.blockRows('../continuous')[-1]
    b = blockTables.read(blockTables.blockStateFiles('.')[-1][1]).last()
    dv = abs(a.vy - b.vy)/abs(a.vy)
    dy = abs(a.y - b.y)/(0.04 - a.y)
    print('continuous: t = %.6g, y = %.10g, v = %.10g' % (a.time, a.y, a.vy))
    print('restarted:  t = %.6g, y = %.10g, v = %.10g' % (b.time, b.y, b.vy))
    c = checks.Report()
    if not (abs(a.time - b.time) < 1e-9 and dv < 1e-6 and dy < 1e-6):
        c.fail('velocity difference %.3g (allowed 1e-6), height %.3g of the fall (allowed 1e-6)' % (dv, dy))
    return c.done()


def copy(path, lines=None):
    """path of this case or ../continuous into ../joined (the same
    relative place), all its lines or the given ones."""
    out = os.path.join('..', 'joined', path[path.index('postProcessing'):])
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if lines is None:
        shutil.copy(path, out)
    else:
        with open(out, 'w') as f:
            f.writelines(lines)


def cut(tEnd):
    first = blockTables.blockStateFiles('../continuous')[0][1]
    table = blockTables.read(first)
    with open(first) as f:
        lines = [l for l in f if l.startswith('#')]
    with open(first) as f:
        data = [l for l in f if not l.startswith('#') and l.strip()]
    keep = [l for l, r in zip(data, table.records()) if r.time <= tEnd]
    copy(first, lines + keep)
    copy(blockTables.blockStateFiles('.')[-1][1])
    return 0


def joined():
    j = blockTables.read('../joined/joined.dat').records()
    s = blockTables.read('../joined/single.dat').records()
    ok = len(j) == len(s) and all(
        abs(a.t - b.t) < 1e-9 and abs(a.v_fall - b.v_fall) <= 1e-6*abs(b.v_fall) + 1e-12
        for a, b in zip(j, s))
    print('joined series: %d samples, the continuous run %d' % (len(j), len(s)))
    c = checks.Report()
    if not ok:
        c.fail('the joined series of the continued run is not the continuous run\'s'
               ' (samples or velocities to 1e-6)')
    return c.done()


if __name__ == '__main__':
    what = sys.argv[1]
    if what == 'cut':
        sys.exit(cut(float(sys.argv[2])))
    sys.exit({'restart': restart, 'joined': joined}[what]())
