#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Fall velocity and table of the overset peer (tests/benchmarks/oversetPeer).

Usage: oversetTable.py -case CASE d rhoRatio g
       oversetTable.py -table OUT "machine line" d rhoRatio g CASE...

-case   reads CASE/log.overPimpleDyMFoam (the sixDoFRigidBodyMotion report
        of each step: "Centre of mass", "Linear velocity"), writes
        CASE/fallVelocity.dat (t, t/t_ref, v_fall, v_fall/u_ref, x, y,
        v_x) and prints the terminal velocity (mean fall velocity of the
        steps with 20 <= t/t_ref <= 25, as tutorials/validation/settlingDisk
        terminalVelocity.py) and its error against 0.570 u_ref
-table  the same for each CASE, then OUT.md and OUT.csv: N, cells (the two
        blockMesh logs), steps, solver CPU s (the last ExecutionTime),
        v_t/u_ref, error %, and the machine line

u_ref = sqrt(pi d/2 (rho_s/rho_f - 1) g), t_ref = d/u_ref. For rhoRatio 1
(no u_ref) the velocities are printed in m/s and t_ref is taken as that of
the reference case (rhoRatio 1.25).
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                '..', 'common'))
import benchTools as bt

REF = 0.570
WINDOW = (20.0, 25.0)
LOG = 'log.overPimpleDyMFoam'

reVec = re.compile(r'\(([^ ]+) ([^ ]+) ([^ )]+)\)')


def readLog(case):
    """Steps [(t, x, y, vx, vy)], number of steps, last ExecutionTime."""
    rows, steps, cpu, t, com = [], 0, None, None, None
    with open(os.path.join(case, LOG)) as f:
        for line in f:
            if line.startswith('Time = '):
                t = float(line.split()[2])
                steps += 1
            elif line.startswith('ExecutionTime = '):
                cpu = float(line.split()[2])
            elif line.startswith('    Centre of mass:'):
                com = [float(x) for x in reVec.search(line).groups()]
            elif line.startswith('    Linear velocity:') and t is not None:
                v = [float(x) for x in reVec.search(line).groups()]
                rows.append((t, com[0], com[1], v[0], v[1]))
    return rows, steps, cpu


def scales(d, ratio, g):
    uRef = math.sqrt(math.pi*d/2*(ratio - 1)*g) if ratio > 1 else 0.0
    tRef = d/(uRef if uRef > 0 else math.sqrt(math.pi*d/2*0.25*g))
    return uRef, tRef


def fall(case, d, ratio, g):
    """Writes CASE/fallVelocity.dat; returns a dict of the run's numbers."""
    uRef, tRef = scales(d, ratio, g)
    rows, steps, cpu = readLog(case)
    u = uRef if uRef > 0 else 1.0
    with open(os.path.join(case, 'fallVelocity.dat'), 'w') as out:
        out.write('# u_ref = %.6g m/s, t_ref = %.6g s (sixDoF report of %s)\n'
                  % (uRef, tRef, LOG))
        out.write('# t t/t_ref v_fall v_fall/u_ref x y v_x\n')
        for t, x, y, vx, vy in rows:
            out.write('%.8g %.8g %.8g %.8g %.8g %.8g %.8g\n'
                      % (t, t/tRef, -vy, -vy/u, x, y, vx))
    window = [-r[4]/u for r in rows if WINDOW[0] <= r[0]/tRef <= WINDOW[1]]
    res = {'case': case, 'steps': steps, 'cpu': cpu, 'vt': None, 'err': None,
           'uRef': uRef, 'tRef': tRef, 'n': len(window),
           'last': rows[-1] if rows else None, 'maxVx': 0.0}
    if rows:
        res['maxVx'] = max(abs(r[3]) for r in rows)
    if window:
        res['vt'] = sum(window)/len(window)
        res['min'], res['max'] = min(window), max(window)
        if uRef > 0:
            res['err'] = (res['vt'] - REF)/REF
    cells = 0
    for c in (case, os.path.join(case, 'diskMesh')):
        if os.path.exists(os.path.join(c, 'log.blockMesh')):
            cells += bt.meshCells(c)
    res['cells'] = cells
    params = os.path.join(case, 'system', 'caseParameters')
    res['N'] = None
    if os.path.exists(params):
        for line in open(params):
            w = line.replace(';', '').split()
            if len(w) == 2 and w[0] == 'N':
                res['N'] = int(w[1])
    return res


def report(r):
    unit = 'u_ref' if r['uRef'] > 0 else 'm/s'
    last = r['last']
    s = ('%s: %d steps, ExecutionTime %s s' % (r['case'], r['steps'], r['cpu']))
    if last:
        s += ('; last t = %.4g s (t/t_ref %.3g), centre (%.6g %.6g), '
              'v_fall %.5g %s, max |v_x| %.3g m/s'
              % (last[0], last[0]/r['tRef'], last[1], last[2],
                 -last[4]/(r['uRef'] or 1), unit, r['maxVx']))
    print(s)
    if r['vt'] is None:
        print('terminal velocity: no samples in t/t_ref = %g..%g' % WINDOW)
    else:
        print('terminal velocity = %.5f %s over %d steps (min %.5f max %.5f)%s'
              % (r['vt'], unit, r['n'], r['min'], r['max'],
                 ', error = %+.2f %% against %.3f' % (100*r['err'], REF)
                 if r['err'] is not None else ''))


def main(argv):
    if len(argv) >= 5 and argv[1] == '-case':
        d, ratio, g = map(float, argv[3:6])
        report(fall(argv[2], d, ratio, g))
        return 0
    if len(argv) >= 8 and argv[1] == '-table':
        out, machine = argv[2], argv[3]
        d, ratio, g = map(float, argv[4:7])
        runs = [fall(c, d, ratio, g) for c in argv[7:]]
        header = ['N = d/h', 'cells', 'steps', 'solver CPU s',
                  'v_t/u_ref', 'error vs 0.570']
        rows = []
        for r in runs:
            rows.append([
                str(r['N']), '{:,}'.format(r['cells']), str(r['steps']),
                '%.0f' % r['cpu'] if r['cpu'] is not None else '-',
                '%.5f' % r['vt'] if r['vt'] is not None else '-',
                '%+.2f %%' % (100*r['err']) if r['err'] is not None else '-'])
        with open(out + '.md', 'w') as f:
            f.write('# Overset peer: overPimpleDyMFoam + sixDoFRigidBodyMotion'
                    ' on the settling disk\n\n')
            f.write('rho_s/rho_f = %g; terminal velocity = mean fall velocity'
                    ' over t/t_ref = %g..%g; one core (serial);'
                    ' tests/benchmarks/oversetPeer/Allrun, README.md there.\n\n'
                    % (ratio, WINDOW[0], WINDOW[1]))
            f.write(bt.table(header, rows))
            f.write('\nMachine: %s\n' % machine)
        with open(out + '.csv', 'w') as f:
            f.write('N,cells,steps,cpu_s,vt_uref,error_percent\n')
            for r in runs:
                f.write('%s,%d,%d,%s,%s,%s\n' % (
                    r['N'], r['cells'], r['steps'],
                    '%.2f' % r['cpu'] if r['cpu'] is not None else '',
                    '%.6f' % r['vt'] if r['vt'] is not None else '',
                    '%.4f' % (100*r['err']) if r['err'] is not None else ''))
            f.write('# %s\n' % machine)
        return 0
    sys.stderr.write(__doc__)
    return 2


if __name__ == '__main__':
    sys.exit(main(sys.argv))
