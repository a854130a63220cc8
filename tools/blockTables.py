# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Read the project's tables by column name (Python standard library;
numpy is used when present, for Table.array and Table.col).

Every table the project reads is a text file of rows of numbers under
'#' comment lines; the last comment line before the first row (the header
line) names the columns, e.g.

    # time block x y z angle vx vy vz omega_x omega_y omega_z ...   (blockState.dat)
    # Time    fluidVolume    mean(magS) ...     (OpenFOAM function objects)

and '# key : value' comment lines (OpenFOAM's writeHeaderValue) are kept as
Table.header. A table without a header line (OpenFOAM's raw sample sets)
gets its names from the caller: read(path, names=[...]).

A function object writes into postProcessing/<name>/<start>/, <start> the
time the run started from; a run continued from a written time leaves one
table per start time, the earlier one also holding the rows the stopped
run wrote after its last written time, which the continuation computes
again. series() joins them: each table is used up to the first row of the
next one (the continuation replaces what it overlaps).

    read(path, names=None)      Table of one file
    rawSet(path, field)         OpenFOAM's raw sample set (x y z field or
                                field_x field_y field_z)
    series(folder, filename)    Table joined over folder/<start>/filename
    table(case_or_path, name)   a file, or the series of
                                <case>/postProcessing/<name>/*/<file>
    blockState(case)            the per-block table of blockSystem,
                                postProcessing/blocks/*/blockState.dat joined
    blockStateFiles(case)       [(start, path)] of those files
    blockKinematics(case)       the dimensionless table of the function
                                object blockKinematics (any name), joined;
                                its header: nDim and the scales L, U, T, W
    elements(t)                 {block: [[ox, oy, oz, r], ...]} of the
                                '# element' lines of such a table
    segments(folder, filename)  [(start, path)] in start-time order
    join(tables)                the rows of tables joined (see above)
    parts(path)                 [(edges, Table)] of a table whose header
                                is repeated after '# edges ...' lines (PkSGS)
    start_time(name)            a folder name as a time, or None

Table: names, rows (lists of floats), header (dict), comments (the text of
every comment line); t.col('x') the column (numpy array with numpy, else a
list), t['x'] the same; t.records() the rows as Row objects (r.x or
r['x']); t.where(block=0) the rows whose column equals the value; t.last(),
len(t), t.array() (rows x columns, numpy).

Used by every script of the project that reads a table (tools/, tests/,
tutorials/).
"""
import os

try:
    import numpy as _np
except ImportError:          # the standard library is enough to read
    _np = None


class MissingData(Exception):
    """A table, a column or rows asked for are not there."""


def start_time(name):
    """The start time a postProcessing folder name stands for, or None."""
    try:
        return float(name)
    except ValueError:
        return None


class Row(dict):
    """One row: row['x'] or row.x."""

    def __getattr__(self, key):
        try:
            return self[key]
        except KeyError:
            raise AttributeError(key)


class Table(object):
    """Rows of numbers with column names."""

    def __init__(self, names, rows, header=None, comments=None, path=None):
        self.names = list(names) if names is not None else None
        self.rows = [list(r) for r in rows]
        self.header = dict(header or {})
        self.comments = list(comments or [])
        self.path = path

    def __len__(self):
        return len(self.rows)

    def index(self, name):
        if self.names is None or name not in self.names:
            raise MissingData('%s: no column %s (columns: %s)'
                              % (self.path, name, self.names))
        return self.names.index(name)

    def has(self, name):
        return self.names is not None and name in self.names

    def col(self, name):
        i = self.index(name)
        values = [r[i] for r in self.rows]
        return _np.array(values) if _np is not None else values

    __getitem__ = col

    def array(self):
        width = len(self.names) if self.names else (
            len(self.rows[0]) if self.rows else 0)
        return _np.array(self.rows, dtype=float).reshape(len(self.rows),
                                                         width)

    def records(self):
        return [Row(zip(self.names, r)) for r in self.rows]

    def last(self):
        if not self.rows:
            raise MissingData('%s: no rows' % self.path)
        return Row(zip(self.names, self.rows[-1]))

    def where(self, **equal):
        idx = [(self.index(k), v) for k, v in equal.items()]
        rows = [r for r in self.rows if all(r[i] == v for i, v in idx)]
        return Table(self.names, rows, self.header, self.comments, self.path)


def _comment(line):
    return line[1:].strip()


def _header_value(text, header):
    key, sep, value = text.partition(':')
    if sep and key.strip() and ' ' not in key.strip():
        header[key.strip()] = value.strip()


def read(path, names=None):
    """The Table of one file (names: the column names of a file without a
    header line)."""
    header, comments, rows = {}, [], []
    lastComment = None
    found = None
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                text = _comment(line)
                comments.append(text)
                _header_value(text, header)
                lastComment = text
                continue
            if not line.strip():
                continue
            if found is None:
                found = lastComment
            rows.append([float(x) for x in line.split()])
    width = max((len(r) for r in rows), default=0)
    rows = [r for r in rows if len(r) == width]
    if names is None:
        if found is None:
            # no rows: the header line is the last comment
            found = lastComment
        words = found.split() if found else []
        if rows and len(words) != width:
            raise MissingData('%s: the header line "%s" does not name its %d'
                              ' columns' % (path, found, width))
        names = words or None
    elif rows and len(names) != width:
        raise MissingData('%s: %d columns, %d names given'
                          % (path, width, len(names)))
    return Table(names, rows, header, comments, path)


def rawSet(path, field):
    """OpenFOAM's raw sample set of one field along an xyz axis (no header
    line): columns x y z and field (a scalar) or field_x field_y field_z."""
    with open(path) as f:
        width = next((len(l.split()) for l in f
                      if l.strip() and not l.startswith('#')), 0)
    names = ['x', 'y', 'z'] + ([field] if width == 4 else
                               [field + '_x', field + '_y', field + '_z'])
    return read(path, names)


def parts(path):
    """[(edges, Table)] of a table whose header is written again after an
    '# edges ...' line (PkSGS with automatic bands, when its max is
    reached); each part's rows use the names of its own header line."""
    out, edges, names, rows, last = [], None, None, [], None
    with open(path) as f:
        for line in f:
            if line.startswith('#'):
                text = _comment(line)
                if text.startswith('edges'):
                    if rows:
                        out.append((edges, Table(names, rows, path=path)))
                        rows, names = [], None
                    edges = [float(x) for x in text.split()[1:]]
                last = text
                continue
            if line.strip():
                if names is None:
                    names = last.split() if last else None
                rows.append([float(x) for x in line.split()])
    if rows:
        out.append((edges, Table(names, rows, path=path)))
    if _np is not None:
        out = [(_np.array(e) if e is not None else None, t) for e, t in out]
    return out


def segments(folder, filename):
    """[(start, path)] of the tables folder/<start>/filename, by start."""
    found = []
    for name in os.listdir(folder) if os.path.isdir(folder) else []:
        start = start_time(name)
        path = os.path.join(folder, name, filename)
        if start is not None and os.path.isfile(path):
            found.append((start, path))
    return sorted(found)


def join(tables):
    """The rows of tables (each a sequence of rows, in start-time order)
    joined: each table's rows before the first row of the next non-empty
    table, then that table's."""
    joined = []
    for rows in tables:
        rows = list(rows)
        if not rows:
            continue
        first = rows[0][0]
        while joined and joined[-1][0] >= first:
            joined.pop()
        joined.extend(rows)
    return joined


def series(folder, filename, names=None):
    """The Table of folder/<start>/filename joined over the start times
    (the header and names of the first table; tables of another width,
    e.g. an empty one, are left out)."""
    found = segments(folder, filename)
    if not found:
        raise MissingData('no %s/<time>/%s' % (folder, filename))
    tables = [read(p, names) for _, p in found]
    width = max(len(t.names or []) for t in tables)
    tables = [t for t in tables if len(t.names or []) == width]
    header, comments = {}, []
    for t in tables:
        header.update(t.header)
        comments = comments or t.comments
    return Table(tables[0].names, join(t.rows for t in tables), header,
                 comments, folder)


def table(where, filename=None, name=None):
    """A table: the file where (a path), or the series of
    <where>/postProcessing/<name>/*/<filename> (where a case); name None:
    the first function object (by name) with such tables and rows."""
    if os.path.isfile(where):
        return read(where)
    if filename is None:
        raise MissingData('%s: not a file' % where)
    base = os.path.join(where, 'postProcessing')
    if os.path.isdir(where) and not os.path.isdir(base):
        # where is a function object's folder (<case>/postProcessing/<name>)
        return series(where, filename)
    names = [name] if name else sorted(
        n for n in (os.listdir(base) if os.path.isdir(base) else [])
        if segments(os.path.join(base, n), filename))
    if not names:
        raise MissingData('%s: no postProcessing/*/*/%s' % (where, filename))
    found = [series(os.path.join(base, n), filename) for n in names]
    withRows = [t for t in found if len(t)]
    return (withRows or found)[0]


def blockState(case):
    """blockSystem's per-block table of a case (or a blockState.dat file):
    postProcessing/blocks/<start>/blockState.dat joined over the start
    times. Columns: time block x y z angle (2D, degrees, continuous) or
    qw qx qy qz (3D), vx vy vz omega_x omega_y omega_z Fhydro_x Fhydro_y
    Fhydro_z Thydro_x Thydro_y Thydro_z Fcontact_x Fcontact_y Fcontact_z
    Tcontact_x Tcontact_y Tcontact_z."""
    if os.path.isfile(case):
        return read(case)
    return table(case, 'blockState.dat', 'blocks')


def blockStateFiles(case):
    """[(start, path)] of the block tables of a case, by start time."""
    return segments(os.path.join(case, 'postProcessing', 'blocks'),
                    'blockState.dat')


def blockKinematics(case):
    """The table of the function object blockKinematics of a case (or a
    blockKinematics.dat file), joined over the start times: Time block and
    the dimensionless columns tStar xStar ... Fcontact_zStar; header: nDim and the
    scales L, U, T, W; comments: the '# element' lines of the blocks it
    writes. The dimensional state is blockState(case)'s."""
    if os.path.isfile(case):
        return read(case)
    return table(case, 'blockKinematics.dat')


def elements(t):
    """{block: [[ox, oy, oz, r], ...]} (numpy arrays (n, 4) with numpy) of
    the lines 'element <block> <element> ox oy oz r' of a table's comments
    (blockKinematics: every written block's elements in its body frame)."""
    out = {}
    for line in t.comments:
        words = line.split()
        if len(words) == 7 and words[0] == 'element' and '<' not in line:
            out.setdefault(int(words[1]), []).append(
                [float(x) for x in words[3:7]])
    if _np is not None:
        out = {b: _np.array(e) for b, e in out.items()}
    return out
