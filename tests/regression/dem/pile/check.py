#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Checks of the dry-DEM regression (tests/regression/dem/pile/Allrun).

Each check reads the block table postProcessing/blocks/<t0>/blockState.dat
of a case run by clumpDEMFoam and compares with an analytic value, printing
PASS/FAIL lines that name the quantity, its value and the allowed range.

    check.py impact   case R V rho E nu scale e law nDim depth
    check.py slide    case theta mu g
    check.py stick    case theta
    check.py oblique  case R vn vt mu e nDim
    check.py pile     case xmin xmax ymin ymax R rho E nu scale depth V nEl
    check.py restart  caseA caseB time
    check.py lShape   case
    check.py listedWalls case
    check.py armour   case xmin xmax ymin ymax zmin zmax rMin shape=nEl ...

The analytic values (docs/method.md section 5), for a contact of an element of
radius R with a rigid wall (R* = R, m* = m, E* = scale E/(1 - nu^2)):
  Hertz:  delta_max = (15 m V^2 / (16 E* sqrt(R)))^(2/5),
          t_c = 2.87 (m^2/(R E*^2 V))^(1/5)
  linear spring matched to Hertz at the reference velocity V (3D: the same
  delta_max when e = 1; 2D: the line contact k = (pi/4) E* depth, no
  matching speed); with damping, the no-tension law's maximum overlap
  for the dashpot that gives the real restitution e, from the 1D equation
  X'' = -X - 2 zeta X' (X = omega0 delta/V) integrated here independently of
  the library (RK4, the contact ends when the force X + 2 zeta X' reaches 0).
"""

import glob
import math
import os
import sys

import numpy as np

import blockTables

failures = 0


def report(name, value, lo, hi):
    """PASS/FAIL line for one number and its allowed range"""
    global failures
    ok = lo <= value <= hi
    if not ok:
        failures += 1
    print("%s %s = %.6g (allowed %.6g .. %.6g)"
          % ("PASS" if ok else "FAIL", name, value, lo, hi))
    return ok


class Rows(object):
    """The rows of one block (2D array a) with the table's column names"""

    def __init__(self, names, a):
        self.names, self.a = names, a

    def col(self, *names):
        idx = [self.names.index(n) for n in names]
        return self.a[:, idx[0]] if len(idx) == 1 else self.a[:, idx]


def table(case):
    """Rows of the block table (every postProcessing/blocks/<t>/
    blockState.dat, all rows), sorted by time: dict block -> Rows"""
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "blocks",
                                          "*", "blockState.dat")))
    if not files:
        print("FAIL no block table in %s" % case)
        sys.exit(1)
    tables = [blockTables.read(f) for f in files]
    names = tables[0].names
    data = np.array([r for t in tables for r in t.rows])
    time, block = names.index("time"), names.index("block")
    out = {}
    for b in np.unique(data[:, block]).astype(int):
        d = data[data[:, block] == b]
        d = d[np.argsort(d[:, time], kind="stable")]
        out[b] = Rows(names, d)
    return out


def columns(d, nDim):
    """time, x (n x 3), v (n x 3), omega (n x 3), angle or quaternion"""
    rotation = ("angle",) if nDim == 2 else ("qw", "qx", "qy", "qz")
    return (d.col("time"), d.col("x", "y", "z"), d.col("vx", "vy", "vz"),
            d.col("omega_x", "omega_y", "omega_z"), d.col(*rotation))


def noTension(zeta, n=20000):
    """Restitution and max X of X'' = -X - 2 zeta X', X(0)=0, X'(0)=1,
    ending when the force X + 2 zeta X' reaches zero (RK4)"""
    tEnd = 2*math.pi + 10*zeta
    h = tEnd/n
    x, v = 0.0, 1.0
    xMax = 0.0

    def f(x, v):
        return v, -x - 2*zeta*v

    for _ in range(n):
        k1 = f(x, v)
        k2 = f(x + h/2*k1[0], v + h/2*k1[1])
        k3 = f(x + h/2*k2[0], v + h/2*k2[1])
        k4 = f(x + h*k3[0], v + h*k3[1])
        xn = x + h/6*(k1[0] + 2*k2[0] + 2*k3[0] + k4[0])
        vn = v + h/6*(k1[1] + 2*k2[1] + 2*k3[1] + k4[1])
        F0, F1 = x + 2*zeta*v, xn + 2*zeta*vn
        if F1 <= 0 or xn <= 0:
            s = F0/(F0 - F1) if F0 != F1 else 1
            return -(v + s*(vn - v)), xMax
        x, v = xn, vn
        xMax = max(xMax, x)
    return -v, xMax


def dampingFor(e):
    """zeta of the no-tension linear contact with real restitution e"""
    lo, hi = 0.0, 5.0
    for _ in range(60):
        mid = 0.5*(lo + hi)
        if noTension(mid, 4000)[0] > e:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def elementMass(R, rho, nDim, depth):
    return rho*(math.pi*R*R*depth if nDim == 2 else 4/3*math.pi*R**3)


def hertzOverlap(m, V, Es, R):
    return (15*m*V*V/(16*Es*math.sqrt(R)))**0.4


def linearStiffness(Rs, Es, ms, V, nDim, depth):
    """linearSpringDashpot's kn: 3D matched to Hertz's overlap at V, 2D the
    line contact per unit depth times the depth"""
    if nDim == 2:
        return math.pi/4*Es*depth
    return 16/15*math.sqrt(Rs)*Es*(15*ms*V*V/(16*math.sqrt(Rs)*Es))**0.2


def checkImpact(case, R, V, rho, E, nu, scale, e, law, nDim, depth):
    """Single element dropped (g = 0) at speed V onto the floor y = 0"""
    t, x, v, _, _ = columns(table(case)[0], nDim)
    m = elementMass(R, rho, nDim, depth)
    Es = scale*E/(1 - nu*nu)
    dH = hertzOverlap(m, V, Es, R)

    overlap = R - x[:, 1]
    inContact = overlap > 0
    if not inContact.any():
        report("%s: max overlap [m]" % case, 0, dH*0.99, dH*1.01)
        return
    last = np.nonzero(inContact)[0][-1]
    eMeas = v[last + 1:, 1].max()/V if last + 1 < len(t) else 0
    dMax = overlap.max()
    dt = t[1] - t[0]

    if law == "hertzMindlin" and e < 1:
        # Damped Hertz: only the restitution has a closed target
        report("%s: restitution" % case, eMeas, e*0.99, e*1.01)
        return
    if law == "hertzMindlin":
        dExp = dH
        tc = 2.87*(m*m/(R*Es*Es*V))**0.2
        tMeas = inContact.sum()*dt
        report("%s: contact time [s]" % case, tMeas,
               tc*0.98 - dt, tc*1.02 + dt)
    else:
        k = linearStiffness(R, Es, m, V, nDim, depth)
        w0 = math.sqrt(k/m)
        zeta = dampingFor(e) if e < 1 else 0.0
        dExp = V/w0*noTension(zeta)[1]
        print("linear spring k = %.6g N/m, zeta = %.6g, Hertz overlap %.6g m"
              % (k, zeta, dH))
    report("%s: max overlap [m]" % case, dMax, dExp*0.99, dExp*1.01)
    report("%s: restitution" % case, eMeas, e*0.99, e*1.01)


def checkOblique(case, R, vn, vt, mu, e, nDim):
    """Oblique impact on the floor y = 0 that slides throughout (Chung & Ooi
    2011 test 4; docs/method.md section 7): the friction impulse mu (1 + e) m vn
    gives vt' = vt - mu (1 + e) vn and the spin
    omega' = -mu (1 + e) vn R m / I, I = 2/5 m R^2 (sphere), 1/2 m R^2 (disc)"""
    t, x, v, w, _ = columns(table(case)[0], nDim)
    after = np.nonzero(R - x[:, 1] > 0)[0][-1] + 1
    k = 2.5 if nDim == 3 else 2.0
    vtExp = vt - mu*(1 + e)*vn
    wExp = -k*mu*(1 + e)*vn/R
    report("%s: rebound normal velocity / vn" % case, v[after, 1]/vn,
           e*0.99, e*1.01)
    report("%s: rebound tangential velocity [m/s]" % case, v[after, 0],
           vtExp - 0.01*abs(vtExp), vtExp + 0.01*abs(vtExp))
    report("%s: rebound spin [rad/s]" % case, w[after, 2],
           wExp - 0.01*abs(wExp), wExp + 0.01*abs(wExp))


def checkSlide(case, theta, mu, g):
    """Plate sliding down a ramp of angle theta: a = g (sin - mu cos)"""
    th = math.radians(theta)
    tan = np.array([math.cos(th), math.sin(th), 0])
    t, x, v, w, ang = columns(table(case)[0], 2)
    s = v @ tan
    sel = (t >= 0.05) & (t <= t[-1])
    a = -np.polyfit(t[sel], s[sel], 1)[0]
    aExp = g*(math.sin(th) - mu*math.cos(th))
    report("%s: sliding acceleration [m/s2]" % case, a, aExp*0.98, aExp*1.02)
    report("%s: tilt change [deg]" % case, abs(ang[-1] - ang[0]), 0, 0.1)


def checkStick(case, theta):
    """Plate on a ramp with mu > tan(theta): stays"""
    t, x, v, w, ang = columns(table(case)[0], 2)
    report("%s: final speed [m/s]" % case, np.linalg.norm(v[-1]), 0, 1e-3)
    report("%s: displacement [m]" % case, np.linalg.norm(x[-1] - x[0]),
           0, 1e-4)


def checkPile(case, xmin, xmax, ymin, ymax, R, rho, E, nu, scale, depth, V,
              nEl):
    """Pile at rest inside the box; overlaps within the static bound:
    no contact carries more than the weight W of all blocks, so no overlap
    exceeds W/k of the softest contact (element-element of two blocks of
    nEl touching elements, the 2D line contact)"""
    tab = table(case)
    tEnd = max(d.col("time")[-1] for d in tab.values())
    vMax = 0
    mTot = 0
    lo = np.array([xmin, ymin])
    hi = np.array([xmax, ymax])
    inside = True
    for b, d in tab.items():
        t, x, v, _, _ = columns(d, 2)
        vMax = max(vMax, np.linalg.norm(v[-1]))
        if not (np.all(x[-1, :2] > lo) and np.all(x[-1, :2] < hi)):
            inside = False
            print("block %d at %s outside the box" % (b, x[-1]))
    report("%s: blocks inside the box (1 = yes)" % case,
           1 if inside else 0, 1, 1)
    report("%s: largest speed at t = %g [m/s]" % (case, tEnd), vMax, 0, 0.01)

    # Static bound: no contact force exceeds the weight of the whole pile;
    # the softest element contact (element-element, the 2D line contact)
    with open(os.path.join(case, "log.clumpDEMFoam")) as f:
        log = f.read()
    overlaps = [float(l.split("max overlap")[1].split()[0])
                for l in log.splitlines() if "max overlap" in l]
    nBlocks = len(tab)
    mEl = elementMass(R, rho, 2, depth)
    Es = scale*E/(1 - nu*nu)/2        # two equal elements
    Rs = R/2
    ms = nEl*mEl/2                    # two blocks of nEl touching elements
    k = linearStiffness(Rs, Es, ms, V, 2, depth)
    W = nBlocks*nEl*mEl*9.81
    bound = W/k
    report("%s: max overlap at rest [m]" % case, overlaps[-1], 0, bound)
    report("%s: max overlap at rest / radius" % case, overlaps[-1]/R,
           0, 0.05)


def checkArmour(case, box, rMin, counts):
    """3D armour units (the named 3D shapes) dropped into a box: at rest
    inside it, no overlap above 2 % of the smallest radius (issue 20), and
    the shape report of every shape (postProcessing/blockShapes/<shape>.dat)
    with its element count and union volume, drawn by tools/shapePicture.py"""
    tab = table(case)
    tEnd = max(d.col("time")[-1] for d in tab.values())
    lo, hi = np.array(box[0::2]), np.array(box[1::2])
    vMax = 0
    inside = True
    for b, d in tab.items():
        t, x, v, _, q = columns(d, 3)
        vMax = max(vMax, np.linalg.norm(v[-1]))
        if not (np.all(x[-1] > lo) and np.all(x[-1] < hi)):
            inside = False
            print("block %d at %s outside the box" % (b, x[-1]))
        report("%s: block %d quaternion norm at the end" % (case, b),
               np.linalg.norm(q[-1]), 1 - 1e-9, 1 + 1e-9)
    report("%s: units inside the box (1 = yes)" % case, 1 if inside else 0, 1, 1)
    report("%s: largest speed at t = %g [m/s]" % (case, tEnd), vMax, 0, 0.01)
    with open(os.path.join(case, "log.clumpDEMFoam")) as f:
        overlaps = [float(l.split("max overlap")[1].split()[0])
                    for l in f if "max overlap" in l]
    report("%s: max overlap at rest / smallest radius" % case,
           overlaps[-1]/rMin, 0, 0.02)

    reports = os.path.join(case, "postProcessing", "blockShapes")
    for name, nEl in counts.items():
        path = os.path.join(reports, name + ".dat")
        if not os.path.isfile(path):
            report("%s: shape report %s.dat written (1 = yes)" % (case, name), 0, 1, 1)
            continue
        header = [l for l in open(path) if l.startswith("#")]
        rows = [l for l in open(path) if l.strip() and not l.startswith("#")]
        n = int(header[1].split("elements")[1])
        report("%s: %s elements in the report" % (case, name), n, nEl, nEl)
        report("%s: %s element rows" % (case, name), len(rows), nEl, nEl)
        el = np.array([[float(v) for v in r.split()] for r in rows])
        volume = float(header[2].split()[2])
        # The union volume: lenses of equal neighbours at the spacing (no
        # three spheres meet in these shapes), or a Monte Carlo estimate
        r = el[0, 3]
        d = np.linalg.norm(el[:, None, :3] - el[None, :, :3], axis=2)
        pairs = d[np.triu_indices(len(el), 1)]
        if np.allclose(el[:, 3], r) and name != "rock":
            lens = [np.pi*(4*r + p)*(2*r - p)**2/12 for p in pairs if p < 2*r]
            exact = len(el)*4/3*np.pi*r**3 - sum(lens)
            report("%s: %s union volume / n V_sphere - pairs V_lens" % (case, name),
                   volume/exact, 1 - 1e-8, 1 + 1e-8)
        else:
            rng = np.random.default_rng(1)
            lo = (el[:, :3] - el[:, 3:]).min(axis=0)
            hi = (el[:, :3] + el[:, 3:]).max(axis=0)
            p = lo + (hi - lo)*rng.random((400000, 3))
            inside = np.zeros(len(p), bool)
            for e in el:
                inside |= np.sum((p - e[:3])**2, axis=1) < e[3]**2
            mc = inside.mean()*np.prod(hi - lo)
            report("%s: %s union volume / Monte Carlo (400,000 points)" % (case, name),
                   volume/mc, 0.99, 1.01)


def checkRestart(caseA, caseB, time):
    """blockState of a run and of its restart identical at time"""
    pa = os.path.join(caseA, time, "uniform", "blockState")
    pb = os.path.join(caseB, time, "uniform", "blockState")
    same = open(pa).read() == open(pb).read()
    report("%s vs %s: blockState at %s identical (1 = yes)"
           % (caseB, caseA, time),
           1 if same else 0, 1, 1)
    ta, tb = table(caseA), table(caseB)
    diff = 0
    for b in ta:
        ra = ta[b].a[np.isclose(ta[b].col("time"), float(time))][-1]
        rb = tb[b].a[np.isclose(tb[b].col("time"), float(time))][-1]
        other = [i for i, n in enumerate(ta[b].names) if n != "time"]
        diff = max(diff, np.abs(ra[other] - rb[other]).max())
    report("%s vs %s: largest difference of the block rows at %s"
           % (caseB, caseA, time),
           diff, 0, 0)


def checkLShape(case):
    """the discs at rest on the floor: y = radius less the static overlap;
    the second thrown up against the ceiling of the lower-right arm (y = 0.1,
    wall faces), overlapping it by less than 5 % of its radius"""
    tab = table(case)
    for b in (0, 1):
        y = tab[b].col("y")[-1]
        report("lShape: disc %d at rest, centre height [m]" % b, y,
               0.005*0.99, 0.005)
    report("lShape: thrown disc, highest centre [m] (ceiling - r = 0.095)",
           tab[1].col("y").max(), 0.09, 0.1 - 0.005*0.95)


def checkListedWalls(case):
    """the free disc on the listed floor, the fixed one where it was"""
    tab = table(case)
    report("listedWalls: resting disc centre height [m]",
           tab[0].col("y")[-1], 0.055 - 0.005*0.01, 0.055)
    x = tab[1].col("x", "y", "z")
    report("listedWalls: fixed disc displacement [m]",
           abs(x[-1] - x[0]).max(), 0, 0)


if __name__ == "__main__":
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "impact":
        checkImpact(args[0], *map(float, args[1:8]), args[8],
                    int(args[9]), float(args[10]))
    elif cmd == "slide":
        checkSlide(args[0], *map(float, args[1:4]))
    elif cmd == "oblique":
        checkOblique(args[0], *map(float, args[1:6]), int(args[6]))
    elif cmd == "stick":
        checkStick(args[0], float(args[1]))
    elif cmd == "pile":
        checkPile(args[0], *map(float, args[1:13]))
    elif cmd == "restart":
        checkRestart(*args[:3])
    elif cmd == "lShape":
        checkLShape(args[0])
    elif cmd == "listedWalls":
        checkListedWalls(args[0])
    elif cmd == "armour":
        checkArmour(args[0], [float(a) for a in args[1:7]], float(args[7]),
                    dict((a.split("=")[0], int(a.split("=")[1]))
                         for a in args[8:]))
    else:
        print("unknown check " + cmd)
        sys.exit(2)
    sys.exit(1 if failures else 0)
