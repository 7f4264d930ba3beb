#!/usr/bin/env python3
"""Plots the history of an `oversea run`/`demo` output directory.

Reads history.csv and writes plots/forces.png: the force on every wall patch
(pressure + viscous, x and y) against time, and the normalised residuals and
continuity error on a log scale. A run with free or held bodies
(`bodies:`) also gets plots/body_loads.png: each body's axial and vertical
force and pitching moment in body axes (X, Z, M), and the clearance between
every two bodies.

usage: plot_history.py OUTPUT_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[1]
    path = os.path.join(out, "history.csv")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"{path}: no rows", file=sys.stderr)
        return 1
    t = [float(r["time"]) for r in rows]
    patches = sorted({k[len("force_pressure_x_"):] for k in rows[0] if k.startswith("force_pressure_x_")})
    fig, (ax_f, ax_r) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    for p in patches:
        for axis in ("x", "y"):
            force = [float(r[f"force_pressure_{axis}_{p}"]) + float(r[f"force_viscous_{axis}_{p}"]) for r in rows]
            ax_f.plot(t, force, label=f"{p}: F{axis}")
    ax_f.set_ylabel("force [N]")
    ax_f.grid(True, alpha=0.3)
    if patches:
        ax_f.legend(loc="best", fontsize=8)
    for key, label in (("residual_ux", "u"), ("residual_uy", "v"), ("residual_uz", "w"), ("residual_p", "p"),
                       ("continuity_error", "continuity")):
        values = [abs(float(r[key])) for r in rows]
        if any(v > 0 for v in values):
            ax_r.semilogy(t, [max(v, 1e-300) for v in values], label=label)
    ax_r.set_xlabel("time [s]")
    ax_r.set_ylabel("normalised residual")
    ax_r.grid(True, which="both", alpha=0.3)
    ax_r.legend(loc="best", fontsize=8)
    fig.suptitle(os.path.basename(os.path.normpath(out)))
    os.makedirs(os.path.join(out, "plots"), exist_ok=True)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "forces.png"), dpi=110)
    plot_body_loads(out, rows, t)
    return 0


def plot_body_loads(out, rows, t):
    """plots/body_loads.png when history.csv has bodies' loads (columns <body>_X, _Z, _M)."""
    bodies = [k[:-2] for k in rows[0] if k.endswith("_M") and k[:-2] + "_Z" in rows[0]]
    if not bodies:
        return
    clearances = [k for k in rows[0] if k.startswith("clearance_")]
    panels = 3 + (1 if clearances else 0)
    fig, axes = plt.subplots(panels, 1, figsize=(9, 2.4 * panels), sharex=True)
    for ax, (suffix, label) in zip(axes, (("X", "axial force X [N]"), ("Z", "vertical force Z [N]\n(body axes, +down)"),
                                          ("M", "pitching moment M [N m]\n(+bow up)"))):
        for b in bodies:
            ax.plot(t, [float(r[f"{b}_{suffix}"]) for r in rows], label=b)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.axhline(0.0, color="k", lw=0.5)
    axes[0].legend(loc="best", fontsize=8)
    if clearances:
        for k in clearances:
            axes[-1].plot(t, [float(r[k]) for r in rows], label=k[len("clearance_"):].replace("|", " to "))
        axes[-1].set_ylabel("clearance [m]")
        axes[-1].set_yscale("log")
        axes[-1].grid(True, which="both", alpha=0.3)
        axes[-1].legend(loc="best", fontsize=8)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(os.path.basename(os.path.normpath(out)) + ": loads on the bodies")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plots", "body_loads.png"), dpi=110)


if __name__ == "__main__":
    sys.exit(main())
