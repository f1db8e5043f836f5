"""Plots of a run (matplotlib figures; the caller saves them)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg") if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline") else None
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from drake_limit_walk.contact_monitor import corner_order  # noqa: E402


def plot_com_and_corners(logs: dict[str, np.ndarray], series: dict[str, np.ndarray], title: str = ""):
    """COM height and the eight sole-corner heights over time (the foundation's stand plot)."""
    t = logs["t"]
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax0.plot(t, logs["com_position"][:, 2] * 1000, color="tab:blue", label="measured COM")
    ax0.set_ylabel("COM height [mm]")
    ax0.legend(loc="best")
    ax0.grid(True, alpha=0.3)
    for i, name in enumerate(corner_order()):
        ax1.plot(t, series["corner_heights"][:, i] * 1000, label=name.replace("_sole_corner_", " "))
    ax1.set_ylabel("sole corner height [mm]")
    ax1.set_xlabel("time [s]")
    ax1.legend(loc="best", ncol=4, fontsize=7)
    ax1.grid(True, alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return fig
