# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""hardCases/snappyBed: snappyBed.py CASE writes the case (background box,
the bed's STL, snappyHexMeshDict, the sphere); snappyBed.py -check CASE
checks the sphere's rest against the bed plane (see Allrun)."""
import math
import os
import sys

import checks
import sceneCase

size = (0.015, 0.012, 0.01)
h = 0.0005
r = 0.00125
slope = math.radians(15.0)
y0 = 0.002                                  # bed height at x = 0
n = (-math.sin(slope), math.cos(slope), 0)  # bed normal, into the liquid


def bedHeight(x, y):
    """Distance of (x, y) above the bed plane."""
    return n[0]*x + n[1]*(y - y0)


def write(case):
    block = {
        'dem': {'contactModel': 'hertzMindlin', 'referenceVelocity': 0.2,
                'youngsModulusScale': 1e-3, 'stepFraction': 0.02},
        'materials': {'stone': {'density': 2000, 'youngsModulus': 1e9,
                                'poissonRatio': 0.3, 'friction': 0.5,
                                'restitution': 0.5}},
        'shapes': {'ball': {'type': 'elements',
                            'elements': '((0 0 0 %g))' % r}},
        'blocks': [{'shape': 'ball', 'material': 'stone',
                    'position': '(0.008 0.0085 0.005)'}],
    }
    coupling = {'maxBlockCourant': 0.25, 'maxVelocity': 2, 'nSubSample': 3}
    sceneCase.write_case(case, size, [int(round(s/h)) for s in size], block,
                         coupling, three_d=True, end_time=1.2,
                         delta_t=1e-4, max_delta_t=2e-3)
    # the bed patch: like the walls
    for name in ('U', 'p_rgh', 'nut'):
        path = os.path.join(case, '0', name)
        text = open(path).read().replace('    walls {', '    "(walls|bed)" {', 1)
        open(path, 'w').write(text)
    # the bed: a plane past the box on every side, as two triangles
    L = 0.05
    xs, zs = (-L, L), (-L, L)
    p = [(x, y0 + x*math.tan(slope), z) for x in xs for z in zs]
    os.makedirs(os.path.join(case, 'constant', 'triSurface'))
    with open(os.path.join(case, 'constant', 'triSurface', 'bed.stl'), 'w') as f:
        f.write('solid bed\n')
        for tri in ((p[0], p[1], p[3]), (p[0], p[3], p[2])):
            f.write('facet normal 0 0 0\n outer loop\n')
            for v in tri:
                f.write('  vertex %.10g %.10g %.10g\n' % v)
            f.write(' endloop\nendfacet\n')
        f.write('endsolid bed\n')
    snappy = '''
castellatedMesh true;
snap            true;
addLayers       false;
geometry
{
    bed.stl { type triSurfaceMesh; name bed; }
}
castellatedMeshControls
{
    maxLocalCells 1000000; maxGlobalCells 2000000; minRefinementCells 0;
    nCellsBetweenLevels 1; maxLoadUnbalance 0.1;
    features ();
    refinementSurfaces { bed { level (0 0); patchInfo { type wall; } } }
    resolveFeatureAngle 30;
    refinementRegions {}
    locationInMesh (0.0075 0.009 0.005);
    allowFreeStandingZoneFaces true;
}
snapControls
{
    nSmoothPatch 3; tolerance 2.0; nSolveIter 100; nRelaxIter 5;
    nFeatureSnapIter 10; implicitFeatureSnap true; explicitFeatureSnap false;
    multiRegionFeatureSnap false;
}
addLayersControls
{
    relativeSizes true; layers {}; expansionRatio 1; finalLayerThickness 0.3;
    minThickness 0.1; nGrow 0; featureAngle 60; nRelaxIter 3;
    nSmoothSurfaceNormals 1; nSmoothNormals 3; nSmoothThickness 10;
    maxFaceThicknessRatio 0.5; maxThicknessToMedialRatio 0.3;
    minMedialAxisAngle 90; nBufferCellsNoExtrude 0; nLayerIter 50;
}
meshQualityControls
{
    maxNonOrtho 65; maxBoundarySkewness 20; maxInternalSkewness 4;
    maxConcave 80; minVol 1e-15; minTetQuality 1e-15; minArea -1;
    minTwist 0.02; minDeterminant 0.001; minFaceWeight 0.05;
    minVolRatio 0.01; minTriangleTwist -1; nSmoothScale 4;
    errorReduction 0.75;
}
mergeTolerance 1e-6;
'''
    sceneCase.foam_file(os.path.join(case, 'system', 'snappyHexMeshDict'),
                        'dictionary', 'snappyHexMeshDict', snappy, 'system')
    sceneCase.foam_file(os.path.join(case, 'system', 'meshQualityDict'),
                        'dictionary', 'meshQualityDict',
                        '#includeEtc "caseDicts/meshQualityDict"\n', 'system')


def check(case):
    os.chdir(case)
    c = checks.Report()
    rows = checks.blockRows()
    log = checks.logSeries()
    tEnd = max(x.time for x in rows)
    last = [x for x in rows if x.time == tEnd][0]
    worst = max(r - bedHeight(x.x, x.y) for x in rows)
    wallGap = last.x - r
    slopeGap = bedHeight(last.x, last.y) - r
    speed = math.sqrt(last.vx**2 + last.vy**2 + last.vz**2)
    uRef = checks.uRef(2*r, 2.0)
    print('sphere at t = %g s: (%.6g, %.6g, %.6g) m, speed %.3g m/s; %.3g r '
          'from the side wall, %.3g r from the slope; largest overlap with '
          'the slope plane %.3g r'
          % (tEnd, last.x, last.y, last.z, speed, wallGap/r, slopeGap/r,
             worst/r))
    if abs(wallGap) > 0.05*r or abs(slopeGap) > 0.05*r:
        c.fail('the sphere is not at rest in the corner of the wall and the '
               'slope (gaps %.3g r, %.3g r; allowed 0.05 r)'
               % (wallGap/r, slopeGap/r))
    if speed > 0.01*uRef:
        c.fail('the sphere still moves at %.3g m/s (allowed 1 %% of u_ref)'
               % speed)
    if worst > 0.05*r:
        c.fail('the sphere overlapped the bed by %.3g r, allowed 0.05 r'
               % (worst/r))
    uMax = max(u for _, u in log['uLiquid'])
    print('largest liquid velocity %.3g m/s' % uMax)
    if not uMax < 2*uRef:
        c.fail('liquid velocity %.3g m/s above 2 u_ref' % uMax)
    return c.done()


if __name__ == '__main__':
    if sys.argv[1] == '-check':
        sys.exit(check(sys.argv[2]))
    write(sys.argv[1])
