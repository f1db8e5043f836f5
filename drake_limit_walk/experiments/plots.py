"""Plots of a run (matplotlib figures; the caller saves them)."""

from __future__ import annotations

import matplotlib

if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from drake_limit_walk.systems.contact_monitor import CORNER_LABELS  # noqa: E402


def plot_com_and_corners(logs: dict[str, np.ndarray], series: dict[str, np.ndarray], title: str = ""):
    """COM height and the eight sole-corner heights over time (the foundation's stand plot)."""
    t = logs["t"]
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax0.plot(t, logs["com_position"][:, 2] * 1000, color="tab:blue", label="measured COM")
    ax0.set_ylabel("COM height [mm]")
    ax0.legend(loc="best")
    ax0.grid(True, alpha=0.3)
    for i, name in enumerate(CORNER_LABELS):
        ax1.plot(t, series["corner_heights"][:, i] * 1000, label=name)
    ax1.set_ylabel("sole corner height [mm]")
    ax1.set_xlabel("time [s]")
    ax1.legend(loc="best", ncol=4, fontsize=7)
    ax1.grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def plot_height(logs: dict[str, np.ndarray], title: str = ""):
    """COM height over time as in the paper's Fig. 3(c, d): referential height (red), desired COM
    (green), actual COM (blue: the IK's achieved COM; dotted: the simulated robot's)."""
    t = logs["t"]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, logs["command"][:, 3], color="red", label="referential height refz")
    ax.plot(t, logs["desired_com"][:, 2], color="green", label="desired COM (integrator)")
    ax.plot(t, logs["achieved_com"][:, 2], color="blue", label="actual COM (IK achieved)")
    ax.plot(t, logs["com_position"][:, 2], color="blue", ls=":", label="actual COM (measured)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("z [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    return fig


def plot_support_com_zmp_feet(logs: dict[str, np.ndarray], title: str = ""):
    """Support-region bounds, COM, ZMP and both feet along x, y and z over time (Figs. 6-8)."""
    t = logs["t"]
    feet = logs["foot_targets"].reshape(len(t), 2, 6)
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    for i, (ax, name) in enumerate(zip(axes, "xyz")):
        if i < 2:
            lo, hi = logs["support_bounds"][:, 2 * i], logs["support_bounds"][:, 2 * i + 1]
            ax.fill_between(t, lo, hi, color="0.85", label="support region S (bounds)")
            ax.plot(t, logs["zmp"][:, i], color="tab:orange", lw=0.8, label="ZMP (in S)")
        ax.plot(t, logs["com_position"][:, i], color="tab:blue", label="COM (measured)")
        ax.plot(t, logs["desired_com"][:, i], color="tab:green", lw=0.8, ls="--", label="COM (desired)")
        ax.plot(t, feet[:, 0, i], color="tab:red", lw=0.8, label="left foot (target)")
        ax.plot(t, feet[:, 1, i], color="tab:purple", lw=0.8, label="right foot (target)")
        if i == 2:
            ax.plot(t, logs["command"][:, 3], color="red", lw=0.8, ls=":", label="refz")
        ax.set_ylabel(f"{name} [m]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper left", fontsize=7, ncol=3)
    axes[2].legend(loc="center left", fontsize=7, ncol=3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return fig
