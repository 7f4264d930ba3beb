#!/usr/bin/env python3
"""Plots the mesh quality of an `oversea mesh`/`run`/`demo` output directory.

Reads summary.json and the grids' .vtu/.pvtu files (through VTK's Python
bindings) and writes plots/mesh_quality.png: per grid, histograms of
non-orthogonality, cell volume and aspect ratio.

usage: plot_mesh_quality.py OUTPUT_DIR
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import (  # noqa: E402
    vtkXMLPUnstructuredGridReader,
    vtkXMLUnstructuredGridReader,
)


def read_cell_fields(path):
    reader = vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu") else vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput().GetCellData()
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[1]
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    grids = summary.get("grids", [])
    if not grids:
        print(f"plot_mesh_quality: no grids in {out}/summary.json", file=sys.stderr)
        return 2
    ranks = summary.get("ranks", 1)
    fields = ["non_orthogonality_deg", "volume", "aspect_ratio"]
    labels = ["non-orthogonality [deg]", "cell volume [m$^3$]", "aspect ratio [-]"]
    fig, axes = plt.subplots(len(grids), len(fields), figsize=(4 * len(fields), 2.6 * len(grids)), squeeze=False)
    for row, grid in enumerate(grids):
        name = grid["name"]
        path = os.path.join(out, "vtk", f"{name}.vtu" if ranks == 1 else f"{name}.pvtu")
        data = read_cell_fields(path)
        for col, (field, label) in enumerate(zip(fields, labels)):
            ax = axes[row][col]
            values = data[field]
            if field == "volume":
                bins = np.logspace(np.log10(values.min()), np.log10(values.max()), 40) if values.min() < values.max() else 20
                ax.set_xscale("log")
            else:
                bins = 40
            ax.hist(values, bins=bins, color="tab:blue", alpha=0.8)
            ax.set_yscale("log")
            ax.set_xlabel(label)
            ax.set_title(f"{name}: {grid['cells']} cells", fontsize=9)
    fig.suptitle(f"mesh quality - case {summary.get('case', '?')}")
    fig.tight_layout()
    plots = os.path.join(out, "plots")
    os.makedirs(plots, exist_ok=True)
    target = os.path.join(plots, "mesh_quality.png")
    tmp = target + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, target)  # atomic, like every oversea output
    print(f"plot_mesh_quality: wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
