#!/usr/bin/env python3
"""Plots of the thesis-experiments harness (fusion_core_thesis_experiments): for every run,
the estimated trajectories against the truth and the centralized filter, and the covariance
of the compass (S1), beacon (S2) and odometer (S3) nodes over time.

    plot_thesis_experiments.py [DIR]      (default output/thesis)
"""
import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NODES = [("s1", "S1 compass", "tab:orange"), ("s2", "S2 beacon", "tab:green"),
         ("s3", "S3 odometer", "tab:purple")]


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0].keys()}


def plot_run(data, name, out):
    alone = name.startswith("case2_exp1")
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot(data["truth_x"], data["truth_y"], "k-", lw=3, alpha=0.35, label="truth")
    ax.plot(data["central_x"], data["central_y"], "b--", lw=1.2, label="centralized EKF")
    for key, label, color in NODES:
        ax.plot(data[key + "_x"], data[key + "_y"], color=color, lw=0.9, label=label)
    if alone:
        ax.plot(data["alone_s2_x"], data["alone_s2_y"], "r:", lw=1.2,
                label="S2 beacon standalone")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"{name}: estimated trajectories")
    fig.tight_layout()
    fig.savefig(out / f"{name}_trajectory.png", dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    t = data["t"]
    for ax, (suffix, label) in zip(axes, [("pxx", "var x (m^2)"), ("pyy", "var y (m^2)"),
                                          ("ptt", "var theta (rad^2)")]):
        ax.semilogy(t, data["central_" + suffix], "b--", lw=1.2, label="centralized")
        for key, node_label, color in NODES:
            ax.semilogy(t, data[key + "_" + suffix], color=color, lw=0.9, label=node_label)
        if alone:
            ax.semilogy(t, data["alone_s2_" + suffix], "r:", lw=1.2, label="S2 standalone")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    axes[2].axhline(math.pi / 180.0, color="gray", lw=0.8, ls="-.",
                    label="compass R = pi/180")
    axes[0].legend(loc="upper right", fontsize=8, ncol=3)
    axes[2].legend(loc="upper right", fontsize=8, ncol=3)
    axes[2].set_xlabel("t (s)")
    axes[0].set_title(f"{name}: node covariances (posterior, at each slot)")
    fig.tight_layout()
    fig.savefig(out / f"{name}_covariance.png", dpi=110)
    plt.close(fig)


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "output/thesis")
    files = sorted(out.glob("*_tracks.csv"))
    if not files:
        sys.exit(f"no *_tracks.csv in {out}: run fusion_core_thesis_experiments first")
    for path in files:
        name = path.name[: -len("_tracks.csv")]
        plot_run(load(path), name, out)
        print(f"wrote {out / (name + '_trajectory.png')}, {out / (name + '_covariance.png')}")


if __name__ == "__main__":
    main()
