#!/usr/bin/python3
# Copyright (C) 2026 the blockSettling authors
# SPDX-License-Identifier: GPL-3.0-or-later (see LICENSE)
"""Snapshots of the blocks from VTK/blocks (first and last written time, or
the times given): discs coloured by block, written to pile.png.

    python3 plotPile.py [case] [timeIndex ...]
"""

import json
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def readVtp(path):
    """Element centres, radii and block ids of a blocks_<i>.vtp file"""
    root = ET.parse(path).getroot()
    arrays = {d.get("Name"): d.text for d in root.iter("DataArray")}
    pts = np.array(root.find(".//Points/DataArray").text.split(),
                   float).reshape(-1, 3)
    centres = np.array(root.find(".//Verts/DataArray").text.split(), int)
    radius = np.array(arrays["radius"].split(), float)
    block = np.array(arrays["blockId"].split(), int)
    return pts[centres], radius[centres], block[centres]


case = sys.argv[1] if len(sys.argv) > 1 else "."
vtkDir = os.path.join(case, "VTK", "blocks")
with open(os.path.join(vtkDir, "blocks.vtp.series")) as f:
    series = json.load(f)["files"]
if len(sys.argv) > 2:
    wanted = ["blocks_%s.vtp" % i for i in sys.argv[2:]]
    series = [s for s in series if s["name"] in wanted]
else:
    series = [series[0], series[-1]]

fig, axes = plt.subplots(1, len(series), figsize=(4*len(series), 5),
                         squeeze=False)
for ax, entry in zip(axes[0], series):
    c, r, b = readVtp(os.path.join(vtkDir, entry["name"]))
    for ci, ri, bi in zip(c, r, b):
        ax.add_patch(plt.Circle(ci[:2], ri, color=plt.cm.tab20(bi % 20)))
    pad = 2*r.max()
    ax.set_xlim(c[:, 0].min() - pad, c[:, 0].max() + pad)
    ax.set_ylim(0, c[:, 1].max() + pad)
    ax.set_aspect("equal")
    ax.set_title("t = %.3g s" % entry["time"])
    ax.set_xlabel("x [m]")
axes[0][0].set_ylabel("y [m]")
fig.tight_layout()
fig.savefig(os.path.join(case, "pile.png"), dpi=100)
print("wrote " + os.path.join(case, "pile.png"))
