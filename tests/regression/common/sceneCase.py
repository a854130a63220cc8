# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Small blockSettlingFoam cases written from Python structures, and their
runs classified: used by the input table (hardCases/inputTable) and the
scene fuzzer (tests/fuzz).

A dictionary is a Python dict (insertion order kept); a value is
- a dict: a sub-dictionary;
- a list of dicts: a list of dictionaries (the blocks of blockProperties);
- a str: written as it is (a word, a number, a list such as "(0 0 0)");
- an int, a float or a bool: a number or true/false.

write_case(case, scene) writes a closed box (all sides walls; one cell
deep with empty front and back in 2D; periodic=True: periodic along x, the
sides x = 0 and x = size cyclic patches left and right; ridge=(xa, ha):
the bed a ridge of two slopes up to (xa, ha), patch bed) with the fvSchemes
and fvSolution of tutorials/validation/settlingDisk; run(case) runs
blockSettlingFoam and returns an Outcome.
"""
import glob
import os
import re
import shutil
import subprocess

PROJECT = os.environ.get('BLOCKSETTLING_PROJECT',
                         os.path.abspath(os.path.join(
                             os.path.dirname(__file__), '..', '..', '..')))
TUTORIAL = os.path.join(PROJECT, 'tutorials', 'validation', 'settlingDisk')


def token(v):
    """One value as OpenFOAM text."""
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, float):
        return '%.10g' % v
    if isinstance(v, (tuple, list)) and all(isinstance(x, (int, float))
                                            for x in v):
        return '(' + ' '.join(token(x) for x in v) + ')'
    return str(v)


def render(d, indent=0):
    """The entries of dict d as OpenFOAM dictionary text."""
    pad = ' ' * indent
    out = []
    for key, v in d.items():
        if isinstance(v, dict):
            out.append('%s%s\n%s{\n%s%s}\n' % (pad, key, pad,
                                               render(v, indent + 4), pad))
        elif isinstance(v, list) and v and all(isinstance(x, dict)
                                                for x in v):
            items = ''.join('%s    {\n%s%s    }\n'
                            % (pad, render(x, indent + 8), pad) for x in v)
            out.append('%s%s\n%s(\n%s%s);\n' % (pad, key, pad, items, pad))
        elif isinstance(v, list) and not v:
            out.append('%s%s ();\n' % (pad, key))
        else:
            out.append('%s%-20s %s;\n' % (pad, key, token(v)))
    return ''.join(out)


def foam_file(path, cls, obj, body, location=None):
    """Write an OpenFOAM file with its FoamFile header."""
    loc = '    location    "%s";\n' % location if location else ''
    with open(path, 'w') as f:
        f.write('FoamFile\n{\n    version     2.0;\n    format      ascii;\n'
                '    class       %s;\n%s    object      %s;\n}\n\n'
                % (cls, loc, obj))
        f.write(body)


def set_list(path, keyword, items):
    """Replace the list entry keyword ( ... ); of the dictionary file path
    (in whatever layout foamDictionary left it) by one item a line."""
    with open(path) as f:
        text = f.read()
    start = re.search(r'^%s\s*\(' % re.escape(keyword), text, flags=re.M)
    if not start:
        raise ValueError('no list %s in %s' % (keyword, path))
    depth, i = 0, start.end() - 1
    while True:
        depth += {'(': 1, ')': -1}.get(text[i], 0)
        i += 1
        if depth == 0:
            break
    end = text.index(';', i) + 1
    body = ''.join('    %s\n' % item for item in items)
    with open(path, 'w') as f:
        f.write(text[:start.start()] + '%s\n(\n%s);' % (keyword, body)
                + text[end:])


def block_mesh(size, cells, three_d, periodic=False):
    """blockMeshDict of a box [0, size] with cells (nx ny nz): walls on
    every side, front and back empty in 2D (one cell deep); periodic: the
    sides x = 0 and x = size cyclic (left, right)."""
    x, y, z = size
    nx, ny, nz = cells
    verts = ' '.join('(%.10g %.10g %.10g)' % p for p in [
        (0, 0, 0), (x, 0, 0), (x, y, 0), (0, y, 0),
        (0, 0, z), (x, 0, z), (x, y, z), (0, y, z)])
    sides = ('(0 1 5 4) (3 7 6 2)' if periodic else
             '(0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)')
    ends = '(0 3 2 1) (4 5 6 7)'
    if three_d:
        patches = 'walls { type wall; faces (%s %s); }' % (sides, ends)
    else:
        patches = ('walls { type wall; faces (%s); }\n'
                   '    frontAndBack { type empty; faces (%s); }'
                   % (sides, ends))
    if periodic:
        patches += ('\n    left { type cyclic; neighbourPatch right; '
                    'faces ((0 4 7 3)); }\n'
                    '    right { type cyclic; neighbourPatch left; '
                    'faces ((1 2 6 5)); }')
    return ('scale 1;\nvertices (%s);\n'
            'blocks ( hex (0 1 2 3 4 5 6 7) (%d %d %d) simpleGrading '
            '(1 1 1) );\nboundary\n(\n    %s\n);\n'
            % (verts, nx, ny, nz, patches))


def ridge_mesh(size, cells, three_d, periodic, ridge):
    """blockMeshDict of the box whose bed is a ridge (xa, ha): two slopes
    from (0, 0) and (size x, 0) up to (xa, ha), the patch bed (wall); two
    blocks of hexahedra, the cells of the box shared by x."""
    x, y, z = size
    nx, ny, nz = cells
    xa, ha = ridge
    nxa = min(nx - 1, max(1, int(round(nx * xa / x))))
    base = [(0, 0), (xa, ha), (xa, y), (0, y), (x, 0), (x, y)]
    verts = ' '.join('(%.10g %.10g %.10g)' % (p[0], p[1], zz)
                     for zz in (0, z) for p in base)
    blocks = [(0, 1, 2, 3), (1, 4, 5, 2)]
    hexes = ' '.join('hex (%d %d %d %d %d %d %d %d) (%d %d %d) simpleGrading '
                     '(1 1 1)' % (b + tuple(i + 6 for i in b) + (n, ny, nz))
                     for b, n in zip(blocks, (nxa, nx - nxa)))

    def quads(pairs):
        return ' '.join('(%d %d %d %d)' % (a, b, b + 6, a + 6)
                        for a, b in pairs)
    ends = ' '.join('(%d %d %d %d) (%d %d %d %d)' % (
        b[0], b[3], b[2], b[1], b[0] + 6, b[1] + 6, b[2] + 6, b[3] + 6)
        for b in blocks)
    walls = quads([(2, 3), (5, 2)] + ([] if periodic else [(3, 0), (4, 5)]))
    patches = 'bed { type wall; faces (%s); }\n' % quads([(0, 1), (1, 4)])
    if three_d:
        patches += '    walls { type wall; faces (%s %s); }' % (walls, ends)
    else:
        patches += ('    walls { type wall; faces (%s); }\n'
                    '    frontAndBack { type empty; faces (%s); }'
                    % (walls, ends))
    if periodic:
        patches += ('\n    left { type cyclic; neighbourPatch right; '
                    'faces (%s); }\n'
                    '    right { type cyclic; neighbourPatch left; '
                    'faces (%s); }' % (quads([(3, 0)]), quads([(4, 5)])))
    return ('scale 1;\nvertices (%s);\nblocks ( %s );\nboundary\n(\n'
            '    %s\n);\n' % (verts, hexes, patches))


def write_fields(case, three_d, periodic=False):
    os.makedirs(os.path.join(case, '0'), exist_ok=True)
    empty = '' if three_d else '    frontAndBack { type empty; }\n'
    if periodic:
        empty += '    "(left|right)" { type cyclic; }\n'
    for name, cls, dims, value, wall in [
            ('U', 'volVectorField', '[0 1 -1 0 0 0 0]', '(0 0 0)',
             'type noSlip;'),
            ('p_rgh', 'volScalarField', '[1 -1 -2 0 0 0 0]', '0',
             'type fixedFluxPressure; value uniform 0;'),
            ('nut', 'volScalarField', '[0 2 -1 0 0 0 0]', '0',
             'type zeroGradient;')]:
        foam_file(os.path.join(case, '0', name), cls, name,
                  'dimensions %s;\ninternalField uniform %s;\n'
                  'boundaryField\n{\n    "(walls|bed)" { %s }\n%s}\n'
                  % (dims, value, wall, empty), '0')


LES = {
    'LESModel': 'SmagorinskyCs', 'turbulence': 'on', 'printCoeffs': 'off',
    'delta': 'cubeRootVol',
    'SmagorinskyCsCoeffs': {'Cs': 0.1},
    'cubeRootVolCoeffs': {'deltaCoeff': 1},
}


def write_case(case, size, cells, block_properties, coupling_properties,
               three_d=False, turbulence='laminar', nu=1e-5, rho=1000,
               g=(0, -9.81, 0), end_time=1e-3, delta_t=1e-4, max_co=0.5,
               max_delta_t=2e-3, np=1, periodic=False, ridge=None):
    """A case in folder case (made new): a box of size (x y z) [m] with
    cells (nx ny nz); block_properties and coupling_properties are dicts
    (or, for the input table, the files' text as a str)."""
    if os.path.exists(case):
        shutil.rmtree(case)
    for sub in ('system', 'constant'):
        os.makedirs(os.path.join(case, sub))
    foam_file(os.path.join(case, 'system', 'blockMeshDict'), 'dictionary',
              'blockMeshDict',
              ridge_mesh(size, cells, three_d, periodic, ridge) if ridge
              else block_mesh(size, cells, three_d, periodic), 'system')
    foam_file(os.path.join(case, 'system', 'controlDict'), 'dictionary',
              'controlDict', render({
                  'application': 'blockSettlingFoam',
                  'startFrom': 'startTime', 'startTime': 0,
                  'stopAt': 'endTime', 'endTime': end_time,
                  'deltaT': delta_t, 'writeControl': 'adjustableRunTime',
                  'writeInterval': end_time, 'purgeWrite': 0,
                  'writeFormat': 'ascii', 'writePrecision': 10,
                  'writeCompression': 'off', 'timeFormat': 'general',
                  'timePrecision': 8, 'runTimeModifiable': 'false',
                  'adjustTimeStep': 'yes', 'maxCo': max_co,
                  'maxDeltaT': max_delta_t}), 'system')
    for name in ('fvSchemes', 'fvSolution'):
        shutil.copy(os.path.join(TUTORIAL, 'system', name),
                    os.path.join(case, 'system', name))
    # periodic: split along y, each cyclic pair kept on one processor
    decompose = {'numberOfSubdomains': np, 'method': 'simple',
                 'coeffs': {'n': ('(1 %d 1)' if periodic else '(%d 1 1)')
                            % np}}
    if periodic:
        decompose['preservePatches'] = '(left right)'
    foam_file(os.path.join(case, 'system', 'decomposeParDict'), 'dictionary',
              'decomposeParDict', render(decompose), 'system')
    sim = {'simulationType': 'laminar'} if turbulence == 'laminar' else \
        {'simulationType': 'LES', 'LES': LES}
    foam_file(os.path.join(case, 'constant', 'turbulenceProperties'),
              'dictionary', 'turbulenceProperties', render(sim), 'constant')
    foam_file(os.path.join(case, 'constant', 'transportProperties'),
              'dictionary', 'transportProperties', render({
                  'transportModel': 'Newtonian', 'nu': nu, 'rho': rho}),
              'constant')
    foam_file(os.path.join(case, 'constant', 'g'), 'uniformDimensionedVectorField',
              'g', 'dimensions [0 1 -2 0 0 0 0];\nvalue %s;\n' % token(g),
              'constant')
    for name, d in (('blockProperties', block_properties),
                    ('couplingProperties', coupling_properties)):
        path = os.path.join(case, 'constant', name)
        if isinstance(d, str):
            with open(path, 'w') as f:
                f.write(d)
        else:
            foam_file(path, 'dictionary', name, render(d), 'constant')
    write_fields(case, three_d, periodic)


class Outcome:
    """A run: rc, log text, number of time steps, the fatal error's kind
    ('io', 'error', None) and text, and what the run wrote (time folders
    other than 0, a 0/uniform, postProcessing files)."""

    def __init__(self, case, rc, log):
        self.rc = rc
        self.log = log
        self.steps = len(re.findall(r'^Time = ', log, re.M))
        self.kind = None
        self.message = ''
        m = re.search(r'--> FOAM FATAL (IO )?ERROR.*?(?=\n\s*From |\nFOAM '
                      r'(parallel run )?exiting|\Z)', log, re.S)
        if m:
            self.kind = 'io' if m.group(1) else 'error'
            self.message = m.group(0)
        self.crashed = ('Foam::sigSegv' in log or 'Foam::sigFpe' in log
                        or rc < 0 or rc > 128) and self.kind is None
        self.written = written(case)

    def first_line(self):
        """The error's first line of text (after the banner)."""
        lines = [l.strip() for l in self.message.split('\n')[1:]
                 if l.strip()]
        return lines[0] if lines else ''


def written(case):
    """What a run wrote into case: time folders other than 0, 0/uniform,
    postProcessing files, processor time folders."""
    out = []
    for d in glob.glob(os.path.join(case, '*')) + \
            glob.glob(os.path.join(case, 'processor*', '*')):
        base = os.path.basename(d)
        if re.match(r'^[-+0-9.eE]+$', base) and float(base) != 0:
            out.append(os.path.relpath(d, case))
    for d in glob.glob(os.path.join(case, '0', 'uniform')) + \
            glob.glob(os.path.join(case, 'processor*', '0', 'uniform')):
        out.append(os.path.relpath(d, case))
    for root, _, files in os.walk(os.path.join(case, 'postProcessing')):
        out += [os.path.relpath(os.path.join(root, f), case) for f in files]
    return out


def run_tool(case, tool, args=(), log_name=None):
    """Run an OpenFOAM tool in case; (rc, log text)."""
    log_name = log_name or 'log.' + tool
    with open(os.path.join(case, log_name), 'w') as log:
        rc = subprocess.call([tool, '-case', case] + list(args), stdout=log,
                             stderr=subprocess.STDOUT)
    with open(os.path.join(case, log_name), errors='replace') as log:
        return rc, log.read()


def mesh(case, np=1):
    """blockMesh (and decomposePar for np > 1); raises on failure."""
    rc, log = run_tool(case, 'blockMesh')
    if rc != 0:
        raise RuntimeError('blockMesh failed in %s:\n%s' % (case, log[-2000:]))
    if np > 1:
        rc, log = run_tool(case, 'decomposePar', ['-force'])
        if rc != 0:
            raise RuntimeError('decomposePar failed in %s:\n%s'
                               % (case, log[-2000:]))


def run(case, np=1, timeout=600):
    """blockSettlingFoam in case (serial, or mpirun -np np -parallel)."""
    cmd = ['blockSettlingFoam', '-case', case]
    if np > 1:
        cmd = ['mpirun', '-np', str(np)] + cmd + ['-parallel']
    env = dict(os.environ, OMPI_MCA_rmaps_base_oversubscribe='1')
    if os.getuid() == 0:
        env.update(OMPI_ALLOW_RUN_AS_ROOT='1',
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM='1')
    logp = os.path.join(case, 'log.blockSettlingFoam')
    with open(logp, 'w') as log:
        try:
            rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT,
                                 timeout=timeout, env=env)
        except subprocess.TimeoutExpired:
            rc = -9
    with open(logp, errors='replace') as log:
        return Outcome(case, rc, log.read())
