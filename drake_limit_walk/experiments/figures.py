"""The paper's figures from fresh runs (``drake-limit-walk figures``).

| file | paper | runs |
|---|---|---|
| ``fig3ab_snapshots.png`` | Fig. 3(a, b) | stand at refz 0.30, naive and bounded: the robot |
| ``fig3cd_height.png`` | Fig. 3(c, d) | the same: referential height, desired COM, actual COM |
| ``fig5ab_snapshots.png`` | Fig. 5(a, b) | forward walk, feet attitude vs corner points: the robot |
| ``fig6_x.png``, ``fig7_y.png``, ``fig8_z.png`` | Figs. 6-8 | the same: S bounds, COM, ZMP, feet along x, y, z |
| ``fig9_crouched.png`` | Fig. 9 | crouched walk (refz 0.20): z over time |
| ``walk_backward.png``, ``walk_sideward.png``, ``walk_turn.png`` | "similar results" | S, COM, ZMP, feet |
| ``claims.json``, ``claims.md`` | | each claim in each setting: holds or not, with its number |

Each figure is drawn once per **setting**, in its own folder: ``physics/`` (the real robot in
MultibodyPlant, the scenario as built in: the proposed method with the package's additions) and
``paper/`` (the `paper` preset: the kinematic robot and the paper's method alone, each
scenario's own integrator, mitigation and feet task kept; docs/paper_setting.md).
``short=True`` shortens every run (for the test suite); the claims are evaluated the same way.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

if matplotlib.get_backend().lower() not in ("agg", "module://matplotlib_inline.backend_inline"):
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from drake_limit_walk.experiments.plots import plot_support_com_zmp_feet  # noqa: E402
from drake_limit_walk.experiments.results import json_text, write_folder  # noqa: E402
from drake_limit_walk.experiments.runner import RunResult, run_scenario  # noqa: E402
from drake_limit_walk.experiments.scenario import load_scenario  # noqa: E402
from drake_limit_walk.experiments.snapshots import render_frames, snapshot_strip  # noqa: E402

# Scenario -> (full duration, short duration) [s].
RUNS = {
    "stand_limit_naive": (5.0, 2.0),
    "stand_limit": (5.0, 2.0),
    "walk_forward_attitude": (10.0, 2.5),
    "walk_forward": (10.0, 2.5),
    "walk_crouched": (10.0, 2.5),
    "walk_backward": (10.0, 2.5),
    "walk_sideward": (10.0, 2.5),
    "walk_turn": (10.0, 2.5),
}


SETTINGS = ("physics", "paper")
SETTING_TITLES = {"physics": "physics, proposed", "paper": "paper setting, kinematic robot"}


def setting_overrides(name: str, setting: str) -> list[str]:
    """The overrides that put scenario ``name`` in ``setting`` ("physics": none; "paper": the
    preset, keeping the scenario's own integrator, mitigation and feet task)."""
    if setting not in SETTINGS:
        raise ValueError(f"setting={setting!r} is not one of {SETTINGS}")
    if setting == "physics":
        return []
    w = load_scenario(name).walking
    return ["preset=paper", f"walking.integrator.mode={w.integrator.mode}",
            f"walking.mitigation.mode={w.mitigation.mode}", f"walking.ik.foot_task={w.ik.foot_task}"]


def _run(name: str, short: bool, progress: bool, setting: str = "physics") -> RunResult:
    full, brief = RUNS[name]
    scenario = load_scenario(name, setting_overrides(name, setting) + [f"duration={brief if short else full}"])
    return run_scenario(scenario, progress=progress)


# (key, what the paper says, holds?(claims), the number shown)
CLAIMS = [
    ("fig3_naive_winds_up", "Fig. 3(a, c): without bounding, the desired COM diverges from the actual one",
     lambda c: _last(c["fig3_naive_gap_m"]) > 0.02, lambda c: f"gap {_last(c['fig3_naive_gap_m']):.3f} m at the end"),
    ("fig3_bounded_stays", "Fig. 3(b, d): with bounding, the desired COM stays at the actual one (gap <= 2 mm)",
     lambda c: c["fig3_bounded_max_gap_m"] <= 0.002, lambda c: f"max gap {c['fig3_bounded_max_gap_m'] * 1e3:.2f} mm"),
    ("fig5_attitude_fails", "Figs. 5(a)-8(a): with the feet attitude constrained, the walk fails",
     lambda c: c["fig5_fell"]["attitude"] or c["fig6_8_zmp_outside_support_fraction"]["attitude"] > 0.05,
     lambda c: f"fell {c['fig5_fell']['attitude']}, ZMP outside S "
               f"{c['fig6_8_zmp_outside_support_fraction']['attitude']:.1%}"),
    ("fig5_corners_walk", "Figs. 5(b)-8(b): with the corner points, it walks with the ZMP inside S",
     lambda c: not c["fig5_fell"]["corners"] and c["fig6_8_zmp_outside_support_fraction"]["corners"] <= 0.05,
     lambda c: f"fell {c['fig5_fell']['corners']}, ZMP outside S "
               f"{c['fig6_8_zmp_outside_support_fraction']['corners']:.1%}"),
    ("stretched_knees", "walk at refz 0.30 with stretched knees (stance knee <= 3 deg on >= half the stance ticks)",
     lambda c: (c["stretched_knee_fraction"]["walk_forward"] or 0) >= 0.5,
     lambda c: f"{(c['stretched_knee_fraction']['walk_forward'] or 0):.0%} of stance ticks"),
    ("fig9_crouched_walks", "Fig. 9: the crouched walk (refz 0.20) walks (0.1 m/s +-20 %, ZMP in S >= 95 %)",
     lambda c: not c["fell"]["walk_crouched"] and abs(c["mean_forward_velocity_mps"]["walk_crouched"] - 0.1) <= 0.02
     and c["zmp_outside_support_fraction"]["walk_crouched"] <= 0.05,
     lambda c: f"{c['mean_forward_velocity_mps']['walk_crouched']:.3f} m/s, ZMP outside S "
               f"{c['zmp_outside_support_fraction']['walk_crouched']:.1%}"),
    ("backward_walks", "backward walk, similar results (no fall, vx -0.1 +-30 %)",
     lambda c: not c["fell"]["walk_backward"] and abs(c["mean_velocity_x_mps"]["walk_backward"] + 0.1) <= 0.03,
     lambda c: f"vx {c['mean_velocity_x_mps']['walk_backward']:.3f} m/s"),
    ("sideward_walks", "sideward walk, similar results (no fall)",
     lambda c: not c["fell"]["walk_sideward"], lambda c: f"fell {c['fell']['walk_sideward']}"),
    ("turn_walks", "turning walk, similar results (no fall, 0.2 rad/s +-30 %)",
     lambda c: not c["fell"]["walk_turn"] and abs(c["mean_yaw_rate_radps"]["walk_turn"] - 0.2) <= 0.06,
     lambda c: f"{c['mean_yaw_rate_radps']['walk_turn']:.3f} rad/s"),
]


def _last(d: dict) -> float:
    return list(d.values())[-1]


def claim_table(per_setting: dict[str, dict]) -> list[dict]:
    """One row per claim and setting: holds (bool) and the measured number (text)."""
    return [{"claim": key, "paper": text, "setting": setting, "holds": bool(holds(c)), "measured": number(c)}
            for key, text, holds, number in CLAIMS for setting, c in per_setting.items()]


def claims_markdown(table: list[dict], short: bool) -> str:
    lines = ["# The paper's claims, measured in each setting" + (" (short runs)" if short else ""), "",
             "| claim | setting | holds | measured |", "|---|---|---|---|"]
    for row in table:
        lines.append(f"| {row['paper']} | {SETTING_TITLES[row['setting']]} | "
                     f"{'yes' if row['holds'] else '**no**'} | {row['measured']} |")
    return "\n".join(lines) + "\n"


def _gap(r: RunResult) -> np.ndarray:
    return np.linalg.norm(r.logs["desired_com"] - r.logs["actual_com"], axis=1)


def fig_height(naive: RunResult, bounded: RunResult):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=False)
    for ax, r, title in ((axes[0], naive, "(c) without bounding (naive)"),
                         (axes[1], bounded, "(d) with bounding")):
        t = r.logs["t"]
        ax.plot(t, r.logs["command"][:, 3], color="red", label="referential height")
        ax.plot(t, r.logs["desired_com"][:, 2], color="green", label="desired COM")
        ax.plot(t, r.logs["achieved_com"][:, 2], color="blue", label="actual COM")
        ax.set_title(title)
        ax.set_xlabel("time [s]")
        ax.set_ylabel("z [m]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylim(0.26, max(0.31, float(naive.logs["desired_com"][:, 2].max()) * 1.05))
    axes[1].set_ylim(0.26, 0.31)
    fig.suptitle("Stand at the kinematic limit (refz 0.30 m): Fig. 3(c, d)")
    fig.tight_layout()
    return fig


def fig_snapshots(runs: list[tuple[str, RunResult]], frames: int, title: str):
    fig, axes = plt.subplots(len(runs), frames, figsize=(1.9 * frames, 2.6 * len(runs)))
    for row, (label, r) in zip(np.atleast_2d(axes), runs):
        t = r.logs["t"]
        times = np.linspace(0.0, t[-1], frames)
        idx = [int(np.searchsorted(t, x)) for x in times]
        idx = [min(i, len(t) - 1) for i in idx]
        q = r.logs["state"]
        images = render_frames(r.built.robot_config, [q[i] for i in idx])
        snapshot_strip(row, images, [t[i] for i in idx], label)
    fig.suptitle(title)
    fig.tight_layout()
    return fig


def fig_axis(attitude: RunResult, corners: RunResult, axis: int):
    name = "xyz"[axis]
    fig, axes = plt.subplots(1, 2, figsize=(12, 4), sharey=True)
    for ax, r, title in ((axes[0], attitude, "(a) feet attitude constrained"),
                         (axes[1], corners, "(b) feet corner points constrained")):
        L = r.logs
        t = L["t"]
        feet = L["foot_targets"].reshape(len(t), 2, 6)
        if axis < 2:
            ax.fill_between(t, L["support_bounds"][:, 2 * axis], L["support_bounds"][:, 2 * axis + 1],
                            color="0.85", label="support region S")
            ax.plot(t, L["zmp"][:, axis], color="tab:orange", lw=0.8, label="ZMP")
        else:
            ax.plot(t, L["command"][:, 3], color="red", lw=0.8, ls=":", label="refz")
        ax.plot(t, L["com_position"][:, axis], color="tab:blue", label="COM")
        ax.plot(t, feet[:, 0, axis], color="tab:red", lw=0.8, label="left foot")
        ax.plot(t, feet[:, 1, axis], color="tab:purple", lw=0.8, label="right foot")
        ax.set_title(title)
        ax.set_xlabel("time [s]")
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel(f"{name} [m]")
    axes[1].legend(fontsize=7, ncol=2)
    fig.suptitle(f"Support region, COM, ZMP and feet ({name}-axis): Fig. {6 + axis}")
    fig.tight_layout()
    return fig


def fig_crouched(r: RunResult, z_min_standing: float | None):
    L = r.logs
    t = L["t"]
    feet = L["foot_targets"].reshape(len(t), 2, 6)
    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(t, L["command"][:, 3], color="red", label="referential height")
    ax.plot(t, L["desired_com"][:, 2], color="green", label="desired COM")
    ax.plot(t, L["com_position"][:, 2], color="blue", label="actual COM")
    ax.plot(t, feet[:, 0, 2], color="tab:red", lw=0.8, label="left foot")
    ax.plot(t, feet[:, 1, 2], color="tab:purple", lw=0.8, label="right foot")
    if z_min_standing is not None:
        ax.axhline(z_min_standing, color="0.4", ls="--", lw=0.8, label="lowest standing COM")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("z [m]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    ax.set_title("Crouched walk, refz 0.20 m below reach: Fig. 9")
    fig.tight_layout()
    return fig


def _claims(runs: dict[str, RunResult], short: bool) -> dict:
    naive, bounded = runs["stand_limit_naive"], runs["stand_limit"]
    att, cor = runs["walk_forward_attitude"], runs["walk_forward"]
    g_naive, t_naive = _gap(naive), naive.logs["t"]
    return {
        "fig3_naive_gap_m": {f"t={x:g}s": float(np.interp(x, t_naive, g_naive))
                             for x in (0.5, 1.0, float(t_naive[-1]))},
        "fig3_bounded_max_gap_m": float(_gap(bounded).max()),
        "fig3_bounded_max_gap_z_m": bounded.metrics["max_com_gap_z_m"],
        "fig5_fell": {"attitude": att.metrics["fell"], "corners": cor.metrics["fell"]},
        "fig6_8_zmp_outside_support_fraction": {
            "attitude": att.metrics["zmp_outside_support_fraction"],
            "corners": cor.metrics["zmp_outside_support_fraction"]},
        "fig8_com_height_max_m": {"attitude": att.metrics["com_height_max_m"],
                                  "corners": cor.metrics["com_height_max_m"]},
        "fig9_com_height_min_m": runs["walk_crouched"].metrics["com_height_min_m"],
        "fig9_fell": runs["walk_crouched"].metrics["fell"],
        **{key: {n: runs[n].metrics[key] for n in runs}
           for key in ("mean_velocity_x_mps", "mean_velocity_y_mps", "mean_yaw_rate_radps",
                       "mean_forward_velocity_mps", "stretched_knee_fraction",
                       "zmp_outside_support_fraction", "fell")},
        "short": short,
    }


def _figures(runs: dict[str, RunResult], z_min_standing: float | None, setting: str) -> dict:
    naive, bounded = runs["stand_limit_naive"], runs["stand_limit"]
    att, cor = runs["walk_forward_attitude"], runs["walk_forward"]
    figures = {
        "fig3cd_height.png": fig_height(naive, bounded),
        "fig3ab_snapshots.png": fig_snapshots(
            [("(a) naive", naive), ("(b) bounded", bounded)], 5,
            "Stand at the kinematic limit: Fig. 3(a, b)"),
        "fig5ab_snapshots.png": fig_snapshots(
            [("(a) attitude", att), ("(b) corners", cor)], 6,
            "Forward walk at refz 0.30 m: Fig. 5(a, b)"),
        "fig6_x.png": fig_axis(att, cor, 0),
        "fig7_y.png": fig_axis(att, cor, 1),
        "fig8_z.png": fig_axis(att, cor, 2),
        "fig9_crouched.png": fig_crouched(runs["walk_crouched"], z_min_standing),
    }
    for name in ("walk_backward", "walk_sideward", "walk_turn"):
        figures[f"{name}.png"] = plot_support_com_zmp_feet(
            runs[name].logs, title=f"{name}: {load_scenario(name).description}")
    for fig in figures.values():  # say which setting, on every figure
        if fig.get_suptitle():
            fig.suptitle(f"{fig.get_suptitle()} [{SETTING_TITLES[setting]}]", fontsize=10)
        else:
            ax = fig.axes[0]
            ax.set_title(f"{ax.get_title()} [{SETTING_TITLES[setting]}]")
    return figures


def make_figures(out_dir: str | Path, *, short: bool = False, progress: bool = False,
                 z_min_standing: float | None = None, settings: tuple[str, ...] = SETTINGS) -> dict:
    """Runs every scenario of `RUNS` in each setting, draws the figures into ``<setting>/``,
    writes claims.json (``settings``: the numbers per setting; ``claims``: `claim_table`) and
    claims.md.

    Returns:
        The contents of claims.json.
    """
    per_setting, figures = {}, {}
    try:
        for setting in settings:
            runs = {name: _run(name, short, progress, setting) for name in RUNS}
            per_setting[setting] = _claims(runs, short)
            figures.update({f"{setting}/{k}": v for k, v in _figures(runs, z_min_standing, setting).items()})
        table = claim_table(per_setting)
        result = {"settings": per_setting, "claims": table, "short": short}

        def writer(tmp: Path) -> None:
            for setting in settings:
                (tmp / setting).mkdir()
            for fname, fig in figures.items():
                fig.savefig(tmp / fname, dpi=100)
            (tmp / "claims.json").write_text(json_text(result), encoding="utf-8")
            (tmp / "claims.md").write_text(claims_markdown(table, short), encoding="utf-8")

        write_folder(out_dir, writer)
    finally:
        for fig in figures.values():
            plt.close(fig)
    return result
