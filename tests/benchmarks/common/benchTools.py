# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Shared post-processing of the blockSettling benchmarks (tests/benchmarks).

stepTimes(log, warm=3)
    Per-step times of an OpenFOAM solver log written by benchRun
    (common/benchFunctions): the steps after the first `warm` ones and
    before the last (which writes the fields) are timed.  Returns a dict:
        steps        number of time steps in the log
        timed        number of timed steps
        cpu          CPU s/step  (ExecutionTime differences)
        wall         wall s/step (the "#wall" stamps before each "Time =")
        flow, coupling, DEM   CPU s/step of blockSettlingFoam's three parts
                     (differences of its "totals:" of the CPU time lines;
                     None for other solvers)
        execution    ExecutionTime of the whole run [s]
coveredCells(case, time=None)
    number of cells with alpha.solid > 0 in <case>/<time>/alpha.solid
    (time: the case's latest time folder when None)
meshCells(case)
    number of cells, from <case>/log.blockMesh
executionTime(case, log='log.blockSettlingFoam')
    the last ExecutionTime of a solver log [CPU s] (None if it has none)
median(values), table(header, rows) (markdown), writeTable(path, header, rows)
"""
import os
import re


def stepTimes(log, warm=3):
    walls, execs, totals = [], [], []
    wallNext = None
    reTot = re.compile(r'totals: flow = ([0-9.eE+-]+) s, coupling = '
                       r'([0-9.eE+-]+) s, DEM = ([0-9.eE+-]+) s')
    with open(log) as f:
        for line in f:
            if line.startswith('#wall '):
                wallNext = float(line.split()[1])
            elif line.startswith('Time = '):
                walls.append(wallNext)
            elif line.startswith('ExecutionTime = '):
                execs.append(float(line.split()[2]))
            else:
                m = reTot.search(line)
                if m:
                    totals.append(tuple(float(x) for x in m.groups()))
    n = len(walls)
    if n < warm + 3 or len(execs) < n:
        raise RuntimeError('%s: %d time steps, need at least %d'
                           % (log, n, warm + 3))
    # steps warm+1 .. n-1 (1-based): between the ends of step warm and n-1
    a, b = warm - 1, n - 2
    timed = b - a
    out = {
        'steps': n,
        'timed': timed,
        'cpu': (execs[b] - execs[a])/timed,
        # wall stamp of "Time =" k+1 marks the end of step k
        'wall': (walls[b + 1] - walls[a + 1])/timed,
        'execution': execs[-1],
        'flow': None, 'coupling': None, 'DEM': None,
    }
    if len(totals) >= n:
        for i, k in enumerate(('flow', 'coupling', 'DEM')):
            out[k] = (totals[b][i] - totals[a][i])/timed
    return out


def meshCells(case):
    with open(os.path.join(case, 'log.blockMesh')) as f:
        for line in f:
            if 'nCells:' in line:
                return int(line.split()[1])
    raise RuntimeError(case + '/log.blockMesh: no nCells')


def executionTime(case, log='log.blockSettlingFoam'):
    """The last ExecutionTime [CPU s] of a case's solver log, None if none."""
    cpu = None
    with open(os.path.join(case, log)) as f:
        for line in f:
            if line.startswith('ExecutionTime = '):
                cpu = float(line.split()[2])
    return cpu


def latestTime(case):
    times = []
    for t in os.listdir(case):
        try:
            times.append((float(t), t))
        except ValueError:
            pass
    return max(times)[1]


def coveredCells(case, time=None):
    if time is None:
        time = latestTime(case)
    path = os.path.join(case, str(time), 'alpha.solid')
    with open(path) as f:
        text = f.read()
    body = text.split('internalField', 1)[1]
    m = re.match(r'\s+uniform\s+([0-9.eE+-]+)', body)
    if m:
        return 0
    m = re.match(r'\s+nonuniform\s+List<scalar>\s+(\d+)\s*\(', body)
    if not m:
        raise RuntimeError(path + ': cannot read internalField')
    n = int(m.group(1))
    values = body[m.end():].split(')', 1)[0].split()[:n]
    return sum(1 for v in values if float(v) > 0)


def median(values):
    v = sorted(values)
    n = len(v)
    return v[n//2] if n % 2 else 0.5*(v[n//2 - 1] + v[n//2])


def table(header, rows):
    lines = ['| ' + ' | '.join(header) + ' |',
             '|' + '|'.join('---' for _ in header) + '|']
    for r in rows:
        lines.append('| ' + ' | '.join(str(x) for x in r) + ' |')
    return '\n'.join(lines) + '\n'


def writeTable(path, header, rows, title=None, notes=()):
    with open(path, 'w') as f:
        if title:
            f.write(title + '\n\n')
        f.write(table(header, rows))
        for n in notes:
            f.write('\n' + n + '\n')


def fmt(x, digits=3):
    if x is None:
        return '-'
    return '%.*g' % (digits, x)
