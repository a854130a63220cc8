# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The 3D added-mass table (addedMass3D.md, .csv) from the runs in WORK.

Usage: addedMass3DTable.py WORK MACHINE      (run by Allrun, from its folder)

For each run WORK/<name> (benchCase as Allrun wrote it, its block table
postProcessing/blocks/0/blockState.dat through tools/blockTables.py):
a0 = (rho_f - rho_s) g / (rho_s + C_a rho_f), C_a = 1/2, signed as vy;
a/a0 the slope of the least-squares line vy = a t + b through steps 1..5,
a1/a0 = vy(t_1)/t_1, e = (R + 1/2)(a0/a - 1) the inertia beyond the
sphere's and the potential flow's, in liquid masses of its volume.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'common'))
import benchTools as bt
import blockTables

G = 9.81
CA = 0.5


def measure(case):
    info = open(os.path.join(case, 'benchCase')).read().split()
    r = dict(zip(info[0::2], info[1::2]))
    R = float(r['ratio'])
    rows = blockTables.blockState(case).where(block=0).records()
    t = np.array([x.time for x in rows if x.time > 0][:5])
    vy = np.array([x.vy for x in rows if x.time > 0][:5])
    a0 = (1 - R)*G/(R + CA)
    a = np.polyfit(t, vy, 1)[0]/a0
    return dict(ratio=R, res=int(r['res']), box=r['box'], dt=float(r['dt']),
                a=a, a1=vy[0]/t[0]/a0, e=(R + CA)*(1/a - 1),
                cells=bt.meshCells(case), cpu=bt.executionTime(case))


def main(work, machine):
    runs = sorted((measure(os.path.join(work, n)) for n in os.listdir(work)
                   if os.path.isfile(os.path.join(work, n, 'benchCase'))),
                  key=lambda r: (r['ratio'], r['res']))
    header = ['rho_s/rho_f', 'N = d/h', 'cells', 'a/a0 (fit 1-5)', 'a1/a0', 'e',
              'e N', 'CPU s']
    rows = [['%g' % r['ratio'], r['res'], r['cells'], '%.4f' % r['a'],
             '%.4f' % r['a1'], '%.3f' % r['e'], '%.2f' % (r['e']*r['res']),
             '' if r['cpu'] is None else bt.fmt(r['cpu'])] for r in runs]
    box = runs[0]['box'] if runs else '?'
    notes = ['Machine: ' + machine + '.',
             'Sphere d = 15 mm at the centre of a closed cube of side %s d '
             '(tutorials/validation/settlingSphere\'s settings), uniform cells '
             'd/N, fixed deltaT = %s s. a0 = (rho_f - rho_s) g/(rho_s + rho_f/2). '
             'Target (issues 18 and 20): a/a0 within 3 %% at d/16.'
             % (box, bt.fmt(runs[0]['dt']) if runs else '?')]
    bt.writeTable('addedMass3D.md', header, rows,
                  '### Added mass of a sphere released from rest '
                  '(tests/benchmarks/addedMass3D)', notes)
    with open('addedMass3D.csv', 'w') as f:
        f.write('ratio,N,cells,a/a0,a1/a0,e,cpu_s\n')
        for r in runs:
            f.write('%g,%d,%d,%.6f,%.6f,%.6f,%s\n'
                    % (r['ratio'], r['res'], r['cells'], r['a'], r['a1'], r['e'],
                       '' if r['cpu'] is None else '%g' % r['cpu']))
    print(open('addedMass3D.md').read())


if __name__ == '__main__':
    main(sys.argv[1], sys.argv[2])
