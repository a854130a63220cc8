# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""The bad-input table (issue 21): every entry of constant/blockProperties
and constant/couplingProperties missing, of the wrong type and out of range,
and a few malformed files, each run through blockSettlingFoam.

    inputTable.py WORK [-doc docs/validation.md] [-only TEXT] [-j N]

Two base cases (2D and 3D boxes) set every entry that the two files read,
and run two steps.  Each change of one entry must give what the table
expects:
- error: a FatalIOError before the first time step that names the file
  and the entry (its keyword; for a missing file the file), and nothing
  written (no time folder but 0, no 0/uniform, no postProcessing file);
- runs: the run ends normally after its steps (an optional entry left out
  takes its default).
An entry of a base case that the spec below does not know is itself a
failure (a new entry must get its row).  Writes WORK/inputTable.md (the
table), prints each failure and ends with "PASS" when there is none; with
-doc it also replaces the table in the given validation.md between the
lines "<!-- inputTable begin -->" and "<!-- inputTable end -->".
"""
import copy
import os
import re
import sys
from concurrent.futures import ThreadPoolExecutor

import sceneCase

# ------------------------------------------------------------------ cases --

MATERIALS = {
    'concrete': {'density': 2300, 'youngsModulus': 3e10, 'poissonRatio': 0.2,
                 'friction': 0.5, 'restitution': 0.5},
    'rock': {'density': 2600, 'youngsModulus': 5e10, 'poissonRatio': 0.25,
             'friction': 0.6, 'restitution': 0.4},
}

COUPLING = {
    'nSubSample': 4, 'maxBlockCourant': 0.25, 'maxVelocity': 5,
    'muSolid': 0.01, 'contactBodyForce': True, 'nReport': 1,
    'nRigidCorrectors': 1, 'nFlowPasses': 2, 'rigidityRelaxation': 1.5,
    'lubrication': True, 'lubricationCells': 1, 'roughness': 1e-6,
}


def base_2d():
    block = {
        'dem': {
            'contactModel': 'linearSpringDashpot',
            'youngsModulusScale': 1e-3, 'stepFraction': 0.02,
            'fixedStep': 0, 'overlapTolerance': 0.02, 'contactMargin': 0,
            'sleepVelocity': 0.001, 'sleepSteps': 10, 'wakeForce': 0.05,
        },
        'vtk': {'circleSegments': 12},
        'meshWalls': {'use': True, 'material': 'concrete', 'maxPlanes': 20,
                      'normalTol': 1e-6, 'offsetTol': 1e-6},
        'walls': {'ledge': {'point': '(0 0.004 0)', 'normal': '(0 1 0)',
                            'material': 'rock'}},
        'materials': copy.deepcopy(MATERIALS),
        'shapes': {
            'plate3': {'type': 'plate', 'nElements': 3, 'radius': 0.003,
                       'spacing': 0.004},
            'sq': {'type': 'square', 'radius': 0.003},
            'pair': {'type': 'elements',
                     'elements': '((0 0 0 0.003) (0.004 0 0 0.003))'},
        },
        'blocks': [
            {'shape': 'plate3', 'material': 'concrete',
             'position': '(0.03 0.07 0)', 'angle': 10,
             'velocity': '(0 -0.01 0)', 'omega': '(0 0 0.1)',
             'fixed': False, 'releaseTime': 0},
            {'shape': 'sq', 'material': 'rock', 'position': '(0.07 0.07 0)',
             'fixed': True},
        ],
        'generate': {
            'shapes': '(pair sq)', 'material': 'concrete', 'number': 2,
            'boxMin': '(0.02 0.02 0)', 'boxMax': '(0.08 0.045 0)',
            'seed': 1, 'angle': 'random', 'maxAttempts': 1000,
            'velocity': '(0 0 0)', 'releaseInterval': 0,
        },
    }
    return dict(size=(0.1, 0.1, 0.0025), cells=(40, 40, 1), three_d=False,
                block_properties=block, coupling_properties=dict(COUPLING))


def base_3d():
    block = {
        'dem': {
            'contactModel': 'hertzMindlin', 'referenceVelocity': 0.5,
            'youngsModulusScale': 1e-3, 'stepFraction': 0.02,
        },
        'materials': {'concrete': dict(MATERIALS['concrete'])},
        'shapes': {'ball': {'type': 'elements',
                            'elements': '((0 0 0 0.006))'}},
        'blocks': [
            {'shape': 'ball', 'material': 'concrete',
             'position': '(0.015 0.02 0.015)', 'angle': 30,
             'axis': '(1 0 0)'},
            {'shape': 'ball', 'material': 'concrete',
             'position': '(0.015 0.04 0.015)',
             'quaternion': '(1 0 0 0)'},
        ],
    }
    coupling = {'maxBlockCourant': 0.25, 'maxVelocity': 5,
                'nSubSample': 3}
    return dict(size=(0.03, 0.06, 0.03), cells=(8, 16, 8), three_d=True,
                block_properties=block, coupling_properties=coupling)


# ------------------------------------------------------------------- spec --
# For each entry (by its keyword; the parent's name where a keyword means
# different things): whether leaving it out is an error, and the wrong
# values to try (each must be an error).  Kinds: s scalar, l label,
# b bool, v vector, w word, d dictionary, L list.

NUM = ['notANumber']          # a word where a number is expected
VEC = ['notAVector', '(1 2)']
BOOL = ['maybe']
LIST = ['notAList']


def spec(path, base):
    """(required, [bad values]) of the entry at path (a tuple of keys; list
    items as ints) in base (a case of base_2d() or base_3d()); None for an
    entry the table does not know."""
    three_d = base['three_d']
    block = base['block_properties']
    key = path[-1]
    parent = path[-2] if len(path) > 1 else ''
    top = path[0]
    if top == 'couplingProperties':
        table = {
            'nSubSample': (False, NUM + ['0', '2.5']),
            'maxBlockCourant': (False, NUM + ['-1', '0']),
            'maxVelocity': (True, NUM + ['-1', '0']),
            'muSolid': (False, NUM + ['-1']),
            'contactBodyForce': (False, BOOL),
            'nReport': (False, NUM + ['-1']),
            'nRigidCorrectors': (False, NUM + ['0']),
            'nFlowPasses': (False, NUM + ['0']),
            'rigidityRelaxation': (False, NUM + ['0', '2.5']),
            # the base sets lubricationCells and roughness, which are an
            # error without lubrication
            'lubrication': (True, BOOL),
            'lubricationCells': (False, NUM + ['0', '-1']),
            'roughness': (False, NUM + ['0', '0.01']),
        }
        return table.get(key)
    if parent == 'dem':
        return {
            'contactModel': (True, ['noSuchModel']),
            'referenceVelocity': (False, NUM + ['0']),
            'youngsModulusScale': (True, NUM + ['0', '2']),
            'stepFraction': (True, NUM + ['0', '-0.1']),
            'fixedStep': (False, NUM + ['-1e-6']),
            'overlapTolerance': (False, NUM + ['-0.1', '1.5']),
            'contactMargin': (False, NUM + ['-1e-4', '0.01']),
            'sleepVelocity': (False, NUM + ['-1']),
            'sleepSteps': (False, NUM + ['0']),
            'wakeForce': (False, NUM + ['0']),
        }.get(key)
    if parent == 'vtk':
        return {'circleSegments': (False, NUM + ['2', '-1'])}.get(key)
    if parent == 'meshWalls':
        return {
            'use': (False, BOOL), 'material': (False, ['noSuchMaterial']),
            'maxPlanes': (False, NUM + ['0']),
            'normalTol': (False, NUM + ['-1']),
            'offsetTol': (False, NUM + ['-1']),
        }.get(key)
    if len(path) == 4 and path[1] == 'walls':
        return {
            'point': (True, VEC), 'normal': (True, VEC + ['(0 0 0)']),
            'material': (False, ['noSuchMaterial']),
        }.get(key)
    if len(path) == 4 and path[1] == 'materials':
        return {
            'density': (True, NUM + ['0', '-1']),
            'youngsModulus': (True, NUM + ['0']),
            'poissonRatio': (True, NUM + ['0.5', '-1']),
            'friction': (True, NUM + ['-0.1']),
            'restitution': (True, NUM + ['0', '1.5']),
        }.get(key)
    if len(path) == 4 and path[1] == 'shapes':
        return {
            'type': (True, ['noSuchShape']),
            'nElements': (True, NUM + ['0', '2.5']),
            'radius': (True, NUM + ['0', '-0.001']),
            'spacing': (False, NUM + ['-0.001']),
            'elements': (True, LIST + ['()', '((0 0 0))', '((0 0 0 -0.003))']
                         + ([] if three_d else ['((0 0 0.001 0.003))'])),
        }.get(key)
    if len(path) == 4 and path[1] == 'blocks':
        return {
            'shape': (True, ['noSuchShape']),
            'material': (True, ['noSuchMaterial']),
            'position': (True, VEC + ['(2 2 0)']),
            'angle': (False, NUM),
            'axis': (False, VEC + ['(0 0 0)']),
            'quaternion': (False, VEC + ['(0 0 0 0)']),
            'velocity': (False, VEC),
            'omega': (False, VEC),
            'fixed': (False, BOOL),
            'releaseTime': (False, NUM + ['-1']),
        }.get(key)
    if parent == 'generate':
        return {
            'shapes': (True, ['(noSuchShape)', '()']),
            'material': (True, ['noSuchMaterial']),
            'number': (True, NUM + ['-1', '2.5']),
            'boxMin': (True, VEC + ['(0.09 0.09 0)']),
            'boxMax': (True, VEC),
            'seed': (False, NUM),
            'angle': (False, ['sometimes']),
            'maxAttempts': (False, NUM + ['0']),
            'velocity': (False, VEC),
            'releaseInterval': (False, NUM + ['-1']),
        }.get(key)
    if len(path) == 2:           # sub-dictionaries of blockProperties
        return {
            'dem': (True, ['1']), 'vtk': (False, ['1']),
            'meshWalls': (False, ['1']), 'walls': (False, ['1']),
            'materials': (True, ['1']), 'shapes': (True, ['1']),
            'blocks': ('generate' not in block, ['1']),
            'generate': (False, ['1']),
        }.get(key)
    if len(path) == 3 and path[1] in ('walls', 'materials', 'shapes'):
        return (path[1] != 'walls', ['1'])  # a named sub-dictionary
    if len(path) == 3 and path[1] == 'blocks':
        return (False, [])                  # one block of the list
    return None


# --------------------------------------------------------------- changes --

def leaves(d, path):
    """(path, value) of every entry of a dictionary structure, parents
    before their entries."""
    for key, v in d.items():
        p = path + (key,)
        yield p, v
        if isinstance(v, dict):
            yield from leaves(v, p)
        elif isinstance(v, list) and all(isinstance(x, dict) for x in v):
            for i, x in enumerate(v):
                yield p + (i,), x
                yield from leaves(x, p + (i,))


def edit(base, path, value):
    """A copy of base with the entry at path set to value (None: removed)."""
    new = copy.deepcopy(base)
    holder = new
    for k in path[:-1]:
        holder = holder[k]
    if value is None:
        del holder[path[-1]]
    else:
        holder[path[-1]] = value
    return new


def describe(path):
    out = []
    for k in path[1:]:
        out.append('[%d]' % k if isinstance(k, int) else '/' + k)
    return ''.join(out).lstrip('/')


class Change:
    def __init__(self, name, base, file, path, change, expect, case_args,
                 keyword):
        self.name = name
        self.base = base
        self.file = file
        self.path = path
        self.change = change
        self.expect = expect
        self.case_args = case_args
        self.keyword = keyword
        self.outcome = None
        self.problems = []


def changes_of(base_name, base):
    out = []
    unknown = []
    files = {'blockProperties': 'block_properties',
             'couplingProperties': 'coupling_properties'}
    for file, arg in files.items():
        dicts = base[arg]
        for path, value in leaves(dicts, (file,)):
            s = spec(path, base)
            if s is None:
                unknown.append(base_name + ': ' + '/'.join(map(str, path)))
                continue
            required, bad = s
            key = path[-1]
            # what the error must name: the keyword; for a named
            # sub-dictionary (a material, a shape, a wall) it or its parent
            keyword = 'blocks' if isinstance(key, int) else key
            if len(path) == 3 and not isinstance(key, int):
                keyword = '(%s|%s)' % (key, path[1])
            # missing
            args = dict(base)
            args[arg] = edit(dicts, path[1:], None)
            out.append(Change('%s %s missing' % (base_name, describe(path)),
                              base_name, file, path, 'missing',
                              'error' if required else 'runs', args,
                              keyword))
            for b in bad:
                args = dict(base)
                args[arg] = edit(dicts, path[1:], b)
                out.append(Change('%s %s = %s' % (base_name, describe(path),
                                                  b),
                                  base_name, file, path, '= ' + b, 'error',
                                  args, keyword))
    return out, unknown


def malformed(base_name, base):
    """Whole-file faults of blockProperties and couplingProperties."""
    out = []
    for file, arg in (('blockProperties', 'block_properties'),
                      ('couplingProperties', 'coupling_properties')):
        text = 'FoamFile { version 2.0; format ascii; class dictionary; ' \
               'object %s; }\n' % file + sceneCase.render(base[arg])
        faults = [
            ('absent file', None),
            ('empty file', ''),
            ('no closing brace', text.replace('}\n', '\n', 1)
             if file == 'blockProperties' else text + 'extra\n{\n a 1;\n'),
            ('a missing semicolon', re.sub(r';\n', '\n', text, count=3)),
            ('binary junk', '\x00\x01\x02FoamFile\xff\xfe{{{;;;\n'),
            ('cut short', text[:len(text)//2]),
        ]
        for label, t in faults:
            args = dict(base)
            args[arg] = t if t is not None else ''
            c = Change('%s %s: %s' % (base_name, file, label), base_name,
                       file, (file,), label, 'error', args, file)
            c.absent = t is None
            out.append(c)
    return out


# ------------------------------------------------------------------- runs --

def run_change(work, i, c):
    case = os.path.join(work, 'c%03d' % i)
    a = c.case_args
    sceneCase.write_case(case, a['size'], a['cells'], a['block_properties'],
                         a['coupling_properties'], three_d=a['three_d'],
                         end_time=2e-4, delta_t=1e-4, max_delta_t=1e-4)
    if getattr(c, 'absent', False):
        os.remove(os.path.join(case, 'constant', c.file))
    sceneCase.mesh(case)
    o = sceneCase.run(case, timeout=300)
    c.outcome = o
    if c.expect == 'runs':
        if o.rc != 0 or o.kind or o.steps < 2:
            c.problems.append('expected a normal run: rc %d, %s, %d steps'
                              % (o.rc, o.kind or 'no error', o.steps))
    else:
        # a file that is not there: OpenFOAM's own "cannot find file"
        # (a FatalError naming the file) is what a user knows
        want = 'error' if getattr(c, 'absent', False) else 'io'
        if o.kind != want:
            c.problems.append('expected a Fatal%sError, got %s (rc %d, %d '
                              'steps)' % ('IO' if want == 'io' else '',
                                      o.kind or ('a crash' if o.crashed
                                                     else 'no error'),
                                          o.rc, o.steps))
        if o.steps:
            c.problems.append('%d time steps before the error' % o.steps)
        if o.kind and c.file not in o.message:
            c.problems.append('the error does not name %s' % c.file)
        if o.kind and not re.search(r'\b%s\b' % c.keyword, o.message):
            c.problems.append('the error does not name %s' % c.keyword)
        if o.written:
            c.problems.append('written: ' + ' '.join(o.written[:4]))
    return c


def cell(text, n=110):
    text = re.sub(r'\s+', ' ', text).replace('|', '/').strip()
    text = re.sub(r'/\S*/(constant|system)/', r'\1/', text)
    return text if len(text) <= n else text[:n - 3] + '...'


def result_text(c):
    o = c.outcome
    if o.kind:
        lines = [l.strip() for l in o.message.split('\n')[1:] if l.strip()]
        # the message proper, then the file line OpenFOAM adds
        msg = ' '.join(l for l in lines if not l.startswith('file:'))
        return ('FatalIOError: ' if o.kind == 'io' else 'FatalError: ') + \
            cell(msg)
    if o.rc == 0:
        return 'runs (%d steps)' % o.steps
    return 'rc %d, no FOAM error' % o.rc


def table(changes):
    rows = ['| case | file | entry | change | expected | result | ok |',
            '|---|---|---|---|---|---|---|']
    for c in changes:
        rows.append('| %s | %s | %s | %s | %s | %s | %s |' % (
            c.base, c.file, describe(c.path) or '(file)', cell(c.change, 40),
            c.expect, result_text(c), 'yes' if not c.problems else
            'NO: ' + cell('; '.join(c.problems), 80)))
    return '\n'.join(rows) + '\n'


def main(argv):
    work = os.path.abspath(argv[0])
    doc = None
    only = None
    jobs = 2
    i = 1
    while i < len(argv):
        if argv[i] == '-doc':
            doc = argv[i + 1]; i += 1
        elif argv[i] == '-only':
            only = argv[i + 1]; i += 1
        elif argv[i] == '-j':
            jobs = int(argv[i + 1]); i += 1
        i += 1
    os.makedirs(work, exist_ok=True)

    changes = []
    unknown = []
    for name, base in (('2D', base_2d()), ('3D', base_3d())):
        # the base itself must run
        changes.append(Change('%s base' % name, name, 'blockProperties',
                              ('blockProperties',), 'none', 'runs', base,
                              ''))
        ch, unk = changes_of(name, base)
        changes += ch + malformed(name, base)
        unknown += unk
    if only:
        changes = [c for c in changes if only in c.name]

    with ThreadPoolExecutor(max_workers=jobs) as ex:
        list(ex.map(lambda a: run_change(work, *a), enumerate(changes)))

    with open(os.path.join(work, 'inputTable.md'), 'w') as f:
        f.write(table(changes))
    failed = [c for c in changes if c.problems]
    for c in failed:
        print('FAIL: %s: %s' % (c.name, '; '.join(c.problems)))
        print('      ' + result_text(c))
    for u in unknown:
        print('FAIL: an entry without a row in the table: ' + u)
    n_err = sum(1 for c in changes if c.outcome.kind == 'io')
    print('%d changes: %d refused with a FatalIOError, %d ran, %d not as '
          'expected' % (len(changes), n_err,
                        sum(1 for c in changes if c.outcome.rc == 0),
                        len(failed)))
    if doc and not only:
        text = open(doc).read()
        begin, end = '<!-- inputTable begin -->', '<!-- inputTable end -->'
        if begin in text and end in text:
            pre, rest = text.split(begin, 1)
            _, post = rest.split(end, 1)
            with open(doc, 'w') as f:
                f.write(pre + begin + '\n' + table(changes) + end + post)
    if failed or unknown:
        return 1
    print('PASS')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
