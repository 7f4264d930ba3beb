#!/usr/bin/env python3
"""Plots the history of an `oversea run`/`demo` output directory.

Reads history.csv and writes plots/forces.png: the force on every wall patch
(pressure + viscous, x and y) against time, and the normalised residuals and
continuity error on a log scale.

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
    return 0


if __name__ == "__main__":
    sys.exit(main())
