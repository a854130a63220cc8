# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Speed against error of the settling disk: blockSettlingFoam's sweep
(settlingDiskSweep/sweep.csv) and the overset peer (oversetPeer*.csv),
measured side by side by speedError/Allrun.

    python3 speedError.py SWEEP.csv PEER.csv "machine line"

writes speedError.md and speedError.png next to this script."""
import csv
import os
import sys


def rows(path):
    with open(path) as f:
        return [r for r in csv.DictReader(l for l in f if not l.startswith('#'))]


def main():
    sweep, peer, machine = sys.argv[1], sys.argv[2], sys.argv[3]
    here = os.path.dirname(os.path.abspath(__file__))
    points = []
    for r in rows(sweep):
        label = 'blockSettlingFoam ' + ('one pass' if r['settings'] == 'base' else r['settings'])
        points.append((label, int(r['res']), float(r['cpu']), 100*float(r['error'])))
    for r in rows(peer):
        points.append(('overPimpleDyMFoam (overset)', int(r['N']), float(r['cpu_s']),
                       float(r['error_percent'])))

    lines = ['### Settling disk: CPU time against error, side by side (tests/benchmarks/speedError)',
             '',
             '| solver, settings | d/h | solver CPU s | error vs 0.570 u_ref |',
             '|---|---|---|---|']
    for p in points:
        lines.append('| %s | %d | %.1f | %+.2f %% |' % p)
    lines += ['', 'Machine: ' + machine, '',
              'Both started together on the 2-core machine (the sweep on one core, the peer '
              'on the other). Error: the mean fall velocity over t/t_ref = 20..25 against '
              'the digitised 0.570 u_ref (Koblitz et al. 2017, about 1 % uncertain).']
    with open(os.path.join(here, 'speedError.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.5))
    markers = {}
    for label, N, cpu, err in points:
        m = markers.setdefault(label, 'osd^v<>'[len(markers) % 7])
        ax.loglog(max(abs(err), 1e-3), cpu, m, label=label if label not in
                  [l.get_label() for l in ax.lines] else None, color='C%d' % list(markers).index(label))
        ax.annotate('d/%d' % N, (max(abs(err), 1e-3), cpu), fontsize=7,
                    xytext=(3, 3), textcoords='offset points')
    ax.axvspan(0.3, 3, color='0.92', zorder=0)
    ax.set_xlabel('|error| of the terminal velocity [%]')
    ax.set_ylabel('solver CPU time [s]')
    ax.set_title('settling disk: speed against error (shaded: the 0.3-3 % of issue 18)', fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(here, 'speedError.png'), dpi=110)


if __name__ == '__main__':
    main()
