#!/usr/bin/env python3
"""Plots a fast-mode manoeuvre (`hydrodynamics: coefficients`) of an `oversea run` output directory.

Reads history.csv (and summary.json's "manoeuvre" figures, if present) and
writes two PNGs into OUTPUT_DIR/plots/:

* manoeuvre.png, against time: depth; pitch and roll; stern planes and rudder
  (and bow planes if they move); speed |(u, v, w)| and the commanded speed;
  the roll stability index U_S with its zero line, and the equilibrium roll;
  the incidence.  A vertical line marks the instability time (the first
  sample with U_S < 0) where there is one, another the emergence time
  (summary.json "time_to_surface_s") of a rising manoeuvre.
* trajectory.png: x against depth (depth down) and the plan view x against y.

The body is found from the column ending in "_roll_stability_index_U_S"
(written only by fast mode).

usage: plot_manoeuvre.py OUTPUT_DIR
"""
import csv
import json
import math
import os
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

US_SUFFIX = "roll_stability_index_U_S"


def read_history(path):
    """The columns of history.csv as lists of floats ('inf', 'nan' included)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def read_figures(out):
    """summary.json's "manoeuvre" object, or {} (a run cut short may have none)."""
    try:
        with open(os.path.join(out, "summary.json")) as f:
            return json.load(f).get("manoeuvre") or {}
    except (OSError, ValueError):
        return {}


def robust_limits(values, cap=None):
    """y-limits for values that may hold inf/nan or huge spikes (U_S tends to
    infinity as the incidence goes to zero, the equilibrium roll blows up where
    equilibrium is lost): the axis shows the meaningful range, data beyond it
    simply leave the plot.  None if there is nothing finite."""
    vals = [v for v in values if math.isfinite(v) and (cap is None or abs(v) <= cap)]
    if not vals:
        return None
    lo, hi = min(vals), max(vals)
    pad = 0.05 * (hi - lo) or 1.0
    return lo - pad, hi + pad


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    out = sys.argv[1]
    path = os.path.join(out, "history.csv")
    if not os.path.isfile(path):
        print(f"{path}: not found (is {out} the output directory of an `oversea run`?)", file=sys.stderr)
        return 1
    h = read_history(path)
    if not h:
        print(f"{path}: no rows", file=sys.stderr)
        return 1
    us_key = next((k for k in h if k.endswith("_" + US_SUFFIX)), None)
    if us_key is None:
        print(f"{path}: no *_{US_SUFFIX} column: not a fast-mode (hydrodynamics: coefficients) run",
              file=sys.stderr)
        return 1
    p = us_key[: -len(US_SUFFIX)]  # e.g. "submarine_"
    body = p.rstrip("_")
    c = lambda q: h[p + q]  # noqa: E731
    t = h["time"]
    figures = read_figures(out)

    us = c(US_SUFFIX)
    instability = next((ti for ti, u in zip(t, us) if u < 0), None)
    emergence = figures.get("time_to_surface_s")
    speed = [math.sqrt(u * u + v * v + w * w) for u, v, w in zip(c("u"), c("v"), c("w"))]

    fig, axes = plt.subplots(3, 2, figsize=(13, 10), sharex=True)
    (ax_z, ax_a), (ax_d, ax_u), (ax_s, ax_i) = axes

    ax_z.plot(t, c("z"), color="C0", label="depth")
    if figures.get("emergence_depth_m") is not None:
        ax_z.axhline(figures["emergence_depth_m"], color="0.5", lw=0.8, ls=":", label="emergence depth")
    ax_z.invert_yaxis()  # z is depth, positive down: the surface at the top
    ax_z.set_ylabel("depth z [m]")

    ax_a.plot(t, c("pitch_deg"), label="pitch")
    ax_a.plot(t, c("roll_deg"), label="roll")
    ax_a.set_ylabel("angle [deg]")

    ax_d.plot(t, c("stern_planes_deg"), label="stern planes")
    ax_d.plot(t, c("rudder_deg"), label="rudder")
    if any(v != 0 for v in c("bow_planes_deg")):
        ax_d.plot(t, c("bow_planes_deg"), label="bow planes")
    ax_d.set_ylabel("deflection [deg]")

    ax_u.plot(t, speed, label="speed |(u, v, w)|")
    ax_u.plot(t, c("commanded_speed"), ls="--", label="commanded speed")
    ax_u.set_ylabel("speed [m/s]")

    # U_S (m/s) and the equilibrium roll (deg) share a panel on two y axes.
    ax_s.plot(t, us, color="C0", label="U_S")
    ax_s.axhline(0, color="k", lw=0.8)
    finite = [u for u in us if math.isfinite(u) and u > 0]
    # U_S is huge near zero incidence: show up to 4x its median so that the
    # zero crossing, the quantity of interest, stays readable.
    lim = robust_limits(us, cap=4 * statistics.median(finite) if finite else None)
    if lim:
        ax_s.set_ylim(min(lim[0], -0.05 * lim[1]), lim[1])
    ax_s.set_ylabel("roll stability index U_S [m/s]", color="C0")
    ax_e = ax_s.twinx()
    ax_e.plot(t, c("equilibrium_roll_deg"), color="C3", label="equilibrium roll")
    lim = robust_limits(c("equilibrium_roll_deg"), cap=90)  # beyond 90 deg it is no equilibrium to plot
    if lim:
        ax_e.set_ylim(*lim)
    ax_e.set_ylabel("equilibrium roll [deg]", color="C3")

    ax_i.plot(t, c("incidence_deg"), label="incidence")
    ax_i.set_ylabel("incidence [deg]")

    for ax in axes.flat:  # the events on every panel, named once (in the depth panel's legend)
        if instability is not None:
            ax.axvline(instability, color="C3", ls="--", lw=1,
                       label=f"U_S < 0 at {instability:.2f} s" if ax is ax_z else None)
        if emergence is not None:
            ax.axvline(emergence, color="C2", ls=":", lw=1.2,
                       label=f"surfaced at {emergence:.2f} s" if ax is ax_z else None)
        ax.grid(True, alpha=0.3)
    for ax in axes.flat:
        # The U_S panel has no legend: its two curves are named by their
        # coloured axis labels (a legend there, placed for one axis, hid the other's curve).
        if ax is not ax_s:
            ax.legend(loc="best", fontsize=8)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    title = f"{os.path.basename(os.path.normpath(out))}: {body}"
    if figures.get("type"):
        title += f", {figures['type']}"
    fig.suptitle(title)
    fig.tight_layout()
    plots = os.path.join(out, "plots")
    os.makedirs(plots, exist_ok=True)
    fig.savefig(os.path.join(plots, "manoeuvre.png"), dpi=110)
    plt.close(fig)

    # Trajectory: elevation (x, depth) and plan view (x, y), start and events marked.
    x, y, z = c("x"), c("y"), c("z")
    events = [(0.0, "start", "ko")]
    if instability is not None:
        events.append((instability, "U_S < 0", "C3o"))
    if emergence is not None:
        events.append((emergence, "surfaced", "C2o"))

    def at(series, when):
        i = min(range(len(t)), key=lambda k: abs(t[k] - when))
        return series[i]

    fig, (ax_xz, ax_xy) = plt.subplots(1, 2, figsize=(13, 5.5))
    ax_xz.plot(x, z, color="C0")
    ax_xz.invert_yaxis()
    ax_xz.set_xlabel("x [m]")
    ax_xz.set_ylabel("depth z [m]")
    ax_xz.set_title("elevation")
    ax_xy.plot(x, y, color="C0")
    ax_xy.set_aspect("equal", adjustable="datalim")  # turning circles must look round
    ax_xy.set_xlabel("x [m]")
    ax_xy.set_ylabel("y [m]")
    ax_xy.set_title("plan view")
    for when, label, style in events:
        ax_xz.plot(at(x, when), at(z, when), style, label=label)
        ax_xy.plot(at(x, when), at(y, when), style, label=label)
    for ax in (ax_xz, ax_xy):
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(os.path.join(plots, "trajectory.png"), dpi=110)
    plt.close(fig)
    print(f"wrote {os.path.join(plots, 'manoeuvre.png')} and trajectory.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
