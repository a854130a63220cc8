#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Fall velocities of the settling-sphere runs against ten Cate et al. (2002).

Usage: settlingSphere.py FLUIDS d RUN...

    FLUIDS   fluids.dat (fluid rho_f mu_f u_inf Re endTime per line)
    d        sphere diameter [m]
    RUN      run folders named <fluid>-res<N> (their
             postProcessing/blocks/*/blockState.dat; tools/blockTables.py)

For each run: the maximum fall velocity u_max (the sphere approaches its
terminal velocity, then slows near the bottom) against
- u_inf of ten Cate et al. (2002, Table 1), and
- the standard drag curve with a wall correction: the unbounded terminal
  velocity of Clift, Grace & Weber (1978, Table 5.2), u_CGW, times Di
  Felice's (1996) wall factor for a sphere on the axis of a tube,
  f = ((1 - l)/(1 - 0.33 l))^a, a = (3.3 + 0.085 Re)/(1 + 0.1 Re), with
  l = d/D of the tube of the container's cross-section area (D = 2 W/sqrt(pi)
  for a square of side W; an approximation for a square container).
Writes settlingSphere.dat and, with matplotlib, settlingSphere.png (u/u_wall
against t u_wall/d, u_wall the drag curve's velocity with the wall factor).
"""
import math
import os
import re
import sys

try:
    import blockTables
except ImportError:     # run without the project's bsPython (etc/RunFunctions)
    sys.path.insert(0, os.path.join(os.environ.get('BLOCKSETTLING_PROJECT', ''),
                                    'tools'))
    import blockTables

RHO_S = 1120.0
G = 9.81
WIDTH = 0.1     # the container's side [m]


def dragCGW(re):
    """Clift, Grace & Weber's standard drag curve C_D(Re), Re <= 1500."""
    w = math.log10(re)
    if re <= 0.01:
        return 3.0/16.0 + 24.0/re
    if re <= 20.0:
        return 24.0/re*(1.0 + 0.1315*re**(0.82 - 0.05*w))
    if re <= 260.0:
        return 24.0/re*(1.0 + 0.1935*re**0.6305)
    return 10.0**(1.6435 - 1.1242*w + 0.1558*w*w)


def terminalCGW(d, rhoF, mu):
    """Unbounded terminal velocity: weight - buoyancy = drag (bisection)."""
    def excess(u):
        re = rhoF*u*d/mu
        return (RHO_S - rhoF)*G*d/6.0 - dragCGW(re)*rhoF*u*u/8.0
    lo, hi = 1e-8, 10.0
    for _ in range(200):
        mid = 0.5*(lo + hi)
        if excess(mid) > 0:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def wallFactorDiFelice(lam, re):
    """Di Felice (1996): u_t in a tube of d/D = lam over u_t unbounded."""
    a = (3.3 + 0.085*re)/(1.0 + 0.1*re)
    return ((1.0 - lam)/(1.0 - 0.33*lam))**a


def terminalInContainer(d, rhoF, mu):
    """u_CGW f(lam, Re), Re of the bounded velocity (fixed point)."""
    lam = d/(2.0*WIDTH/math.sqrt(math.pi))
    u0 = terminalCGW(d, rhoF, mu)
    u = u0
    for _ in range(50):
        u = u0*wallFactorDiFelice(lam, rhoF*u*d/mu)
    return u


def readFluids(path):
    fluids = {}
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith('#'):
                w = line.split()
                fluids[w[0]] = dict(rho=float(w[1]), mu=float(w[2]),
                                    uInf=float(w[3]), re=float(w[4]))
    return fluids


def main(argv):
    if len(argv) < 4:
        sys.stderr.write(__doc__)
        return 2
    fluids = readFluids(argv[1])
    d = float(argv[2])
    results = []
    for run in argv[3:]:
        m = re.match(r'(.+)-res(\d+)$', os.path.basename(os.path.normpath(run)))
        if not m or m.group(1) not in fluids:
            sys.stderr.write('settlingSphere.py: %s is not <fluid>-res<N>\n' % run)
            return 1
        name, n = m.group(1), int(m.group(2))
        fl = fluids[name]
        rows = blockTables.blockState(run).where(block=0).records()
        if not rows:
            sys.stderr.write('settlingSphere.py: no block table in %s\n' % run)
            return 1
        t = [r.time for r in rows]
        u = [-r.vy for r in rows]
        k = max(range(len(u)), key=lambda i: u[i])
        if k == len(u) - 1:
            sys.stderr.write('settlingSphere.py: %s still accelerates at its '
                             'end (t = %g s)\n' % (run, t[-1]))
            return 1
        uCGW = terminalCGW(d, fl['rho'], fl['mu'])
        uWall = terminalInContainer(d, fl['rho'], fl['mu'])
        results.append(dict(fluid=name, n=n, re=fl['re'], uMax=u[k], tMax=t[k],
                            uInf=fl['uInf'], uCGW=uCGW, uWall=uWall, t=t, u=u))

    with open('settlingSphere.dat', 'w') as f:
        f.write('# Settling sphere: u_max against ten Cate et al. (2002), Table 1 '
                '(u_inf), and against Clift-Grace-Weber with the wall factor of '
                'Di Felice (1996) (u_wall)\n'
                '# fluid Re N u_max[m/s] t_max[s] u_inf[m/s] error_inf '
                'u_CGW[m/s] u_wall[m/s] error_wall\n')
        for r in sorted(results, key=lambda r: (r['fluid'], r['n'])):
            err = r['uMax']/r['uInf'] - 1.0
            errW = r['uMax']/r['uWall'] - 1.0
            line = '%-4s %5.1f %3d %.5f %.4f %.4f %+.4f %.5f %.5f %+.4f' % (
                r['fluid'], r['re'], r['n'], r['uMax'], r['tMax'], r['uInf'],
                err, r['uCGW'], r['uWall'], errW)
            f.write(line + '\n')
            print('%s Re %.1f d/%d: u_max %.5f m/s at t %.3f s; ten Cate u_inf '
                  '%.3f: %+.2f %%; CGW with the wall factor %.4f: %+.2f %%'
                  % (r['fluid'], r['re'], r['n'], r['uMax'], r['tMax'],
                     r['uInf'], 100*err, r['uWall'], 100*errW))

    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return 0
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colours = {}
    for r in sorted(results, key=lambda r: (r['fluid'], r['n'])):
        c = colours.setdefault(r['fluid'], 'C%d' % len(colours))
        style = '-' if r['n'] == max(s['n'] for s in results
                                     if s['fluid'] == r['fluid']) else '--'
        ax.plot([x*r['uWall']/d for x in r['t']], [v/r['uWall'] for v in r['u']],
                style, color=c, label='%s (Re %.0f), d/%d' % (r['fluid'], r['re'], r['n']))
        if math.isfinite(r['uInf']):
            ax.axhline(r['uInf']/r['uWall'], color=c, lw=0.8, ls=':')
    ax.axhline(1.0, color='k', lw=0.8)
    ax.set_xlabel('t u_wall / d')
    ax.set_ylabel('u / u_wall (Clift-Grace-Weber, Di Felice wall factor)')
    ax.set_title('Settling sphere; dotted: ten Cate et al. (2002) u_inf', fontsize=9)
    ax.set_ylim(0, 1.15)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig('settlingSphere.png', dpi=120)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
