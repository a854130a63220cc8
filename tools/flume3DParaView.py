# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""3D images of a blockSettlingFoam case with ParaView, without a display.

Usage (ParaView's pvbatch; on a machine without a display under xvfb-run):

    pvbatch tools/flume3DParaView.py CASE [--out DIR] [--time T]
    xvfb-run -a pvbatch tools/flume3DParaView.py CASE ...

    CASE    the case folder (its <name>.foam, or one is made, and
            VTK/blocks/blocks.vtp.series written by the solver); a case
            not reconstructed is read from its processor folders
    --out   the images' folder (default CASE/images)
    --time  the time to draw (default: the latest written time)

Writes paraview_side.png (the mid-plane z = 0 coloured by |U|, the blocks'
spheres in front of it, seen along -z) and paraview_3d.png (the same in a
perspective view from above the flume's side). The blocks are the solver's
VTK output: every element a point with its radius, drawn as a sphere glyph
of that radius.
"""
import argparse
import glob
import json
import os

from paraview.simple import (ColorBy, Glyph, GetActiveViewOrCreate, GetColorTransferFunction,
                             Hide, OpenFOAMReader, Render, SaveScreenshot, Show, Slice,
                             UpdatePipeline, XMLPolyDataReader)


def blocksFile(case, time):
    """The VTK file of the blocks nearest to time (VTK/blocks/blocks.vtp.series)."""
    series = os.path.join(case, 'VTK', 'blocks', 'blocks.vtp.series')
    with open(series) as f:
        files = json.load(f)['files']
    best = min(files, key=lambda e: abs(float(e['time']) - time))
    return os.path.join(case, 'VTK', 'blocks', best['name']), float(best['time'])


def latestTime(case):
    times = []
    for d in glob.glob(os.path.join(case, '[0-9]*')) \
            + glob.glob(os.path.join(case, 'processor0', '[0-9]*')):
        try:
            times.append(float(os.path.basename(d)))
        except ValueError:
            pass
    if not times:
        raise SystemExit('flume3DParaView.py: no written time in %s' % case)
    return max(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('case')
    ap.add_argument('--out', default=None)
    ap.add_argument('--time', type=float, default=None)
    a = ap.parse_args()
    case = os.path.abspath(a.case)
    out = a.out or os.path.join(case, 'images')
    os.makedirs(out, exist_ok=True)
    foam = (glob.glob(os.path.join(case, '*.foam')) or [None])[0]
    if foam is None:
        foam = os.path.join(case, 'case.foam')
        open(foam, 'w').close()
    time = a.time if a.time is not None else latestTime(case)
    vtp, tBlocks = blocksFile(case, time)

    flow = OpenFOAMReader(FileName=foam)
    if not glob.glob(os.path.join(case, '[1-9]*')) and os.path.isdir(os.path.join(case, 'processor0')):
        flow.CaseType = 'Decomposed Case'
    flow.MeshRegions = ['internalMesh']
    flow.CellArrays = ['U']
    UpdatePipeline(time=time, proxy=flow)
    plane = Slice(Input=flow)
    plane.SliceType = 'Plane'
    plane.SliceType.Origin = [0, 0, 0]
    plane.SliceType.Normal = [0, 0, 1]

    blocks = XMLPolyDataReader(FileName=[vtp])
    spheres = Glyph(Input=blocks, GlyphType='Sphere')
    spheres.ScaleArray = ['POINTS', 'radius']
    spheres.ScaleFactor = 2.0          # the glyph's sphere has radius 1/2
    spheres.GlyphMode = 'All Points'
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 16

    view = GetActiveViewOrCreate('RenderView')
    view.ViewSize = [1400, 900]
    view.ViewTime = time
    view.OrientationAxesVisibility = 1
    shownPlane = Show(plane, view)
    ColorBy(shownPlane, ('POINTS', 'U', 'Magnitude'))
    shownPlane.SetScalarBarVisibility(view, True)
    GetColorTransferFunction('U').ApplyPreset('Viridis (matplotlib)', True)
    shownSpheres = Show(spheres, view)
    ColorBy(shownSpheres, None)
    shownSpheres.DiffuseColor = [0.85, 0.85, 0.85]
    Hide(flow, view)

    # Side view along -z (the spheres in front of the mid-plane, z > 0, show)
    # and a perspective from above one side of the flume
    for name, position, focus in (('side', [0, 0.1, 1.0], [0, 0.1, 0]),
                                  ('3d', [0.25, 0.35, 0.45], [0, 0.03, 0])):
        view.CameraPosition = position
        view.CameraFocalPoint = focus
        view.CameraViewUp = [0, 1, 0]
        view.ResetCamera()
        Render(view)
        SaveScreenshot(os.path.join(out, 'paraview_%s.png' % name), view,
                       ImageResolution=[1400, 900])
    print('flume3DParaView.py: t = %g s (blocks of t = %g s): %s, %s'
          % (time, tBlocks, os.path.join(out, 'paraview_side.png'),
             os.path.join(out, 'paraview_3d.png')))


if __name__ == '__main__':
    main()
