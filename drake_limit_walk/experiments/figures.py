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


# The same claims on another robot (ours): each run of `RUNS` as that robot's analog, a built-in
# of its own with the mighty scenario's differences as overrides. The commands are mighty's
# scaled as JVRC-1's sizes are (docs/robots.md: speeds x 1.73, yaw rates / 1.73), refz above its
# reach (0.95 m against 0.883 m, as 0.30 against 0.292) or below its lowest COM (0.40 m).
ROBOT_RUNS = {
    "mighty": {name: (name, []) for name in RUNS},
    "jvrc1": {
        "stand_limit_naive": ("jvrc1_stand_limit", ["walking.integrator.mode=naive", "walking.mitigation.mode=none",
                                                    "walking.task_weights.gap_scaling=false"]),
        "stand_limit": ("jvrc1_stand_limit", []),
        "walk_forward_attitude": ("jvrc1_walk_limit", ["walking.ik.foot_task=attitude"]),
        "walk_forward": ("jvrc1_walk_limit", []),
        "walk_crouched": ("jvrc1_walk_crouched", ["walking.schedule[0].vx=0.17"]),  # (its built-in: 0.1)
        "walk_backward": ("jvrc1_walk_limit", ["walking.schedule=[{start: 0.0, vx: -0.17, refz: 0.95}]"]),
        "walk_sideward": ("jvrc1_walk_limit", ["walking.schedule=[{start: 0.0, vy: 0.087, refz: 0.95}, "
                                               "{start: 5.0, vy: -0.087, refz: 0.95}]"]),
        "walk_turn": ("jvrc1_walk_limit", ["walking.schedule=[{start: 0.0, vx: 0.087, yaw_rate: 0.115, refz: 0.95}]"]),
    },
}
ROBOTS = tuple(ROBOT_RUNS)

SETTINGS = ("physics", "paper")
SETTING_TITLES = {"physics": "physics, proposed", "paper": "paper setting, kinematic robot"}


def setting_overrides(name: str, setting: str, overrides: list[str] | tuple = ()) -> list[str]:
    """The overrides that put scenario ``name`` (with ``overrides``) in ``setting`` ("physics":
    none; "paper": the preset, keeping the scenario's own integrator, mitigation and feet task)."""
    if setting not in SETTINGS:
        raise ValueError(f"setting={setting!r} is not one of {SETTINGS}")
    if setting == "physics":
        return []
    w = load_scenario(name, list(overrides)).walking
    return ["preset=paper", f"walking.integrator.mode={w.integrator.mode}",
            f"walking.mitigation.mode={w.mitigation.mode}", f"walking.ik.foot_task={w.ik.foot_task}"]


def figure_scenario(name: str, short: bool, setting: str = "physics", robot: str = "mighty", extra: tuple | list = ()):
    """The loaded scenario of the run ``name`` on ``robot`` in ``setting``; ``extra``: the
    caller's ``KEY=VALUE`` overrides, applied to every run after its own (`figures --set`)."""
    full, brief = RUNS[name]
    scenario, overrides = ROBOT_RUNS[robot][name]
    # The preset first (it comes first on a command line), then the run's own differences.
    return load_scenario(scenario, setting_overrides(scenario, setting, overrides) + overrides + list(extra)
                         + [f"duration={brief if short else full}"])


# A walk "holds" only if it follows its command: the main axis's achieved / commanded (heading
# frame, whole strides) within this band (ours; the ablation's "off command" band).
WALK_TRACKING_BAND = (0.7, 1.3)
# "Stands still" (Fig. 3(b)'s sub-claim): the COM's horizontal travel after the first second
# below this [m] (ours: the servo's own sag is a fraction of a millimetre).
STAND_STILL_TRAVEL = 0.005
# The measured centre of pressure counts as inside the support polygon on at least this fraction
# of the ticks for "the ZMP inside S" to hold in physics (ours: the designed ZMP's 5 %).
COP_INSIDE_MIN = 0.95


def _scale(c: dict) -> float:
    """The claims' lengths scale with the robot (ours): its COM-height reach over mighty's (1 for
    mighty; the claims' numbers in their texts are mighty's)."""
    return c.get("length_scale", 1.0)


def _ratio(c: dict, run: str, axis: str) -> float | None:
    return c[f"{axis}_tracking_ratio"].get(run)


def _tracks(c: dict, run: str, axis: str, band=WALK_TRACKING_BAND) -> bool:
    r = _ratio(c, run, axis)
    return not c["fell"][run] and r is not None and band[0] <= r <= band[1]


def _walk_text(c: dict, run: str, axis: str) -> str:
    r = _ratio(c, run, axis)
    return f"fell {c['fell'][run]}, {axis} {'–' if r is None else format(r, '.2f')} of the command"


# (key, what the paper says, the walk it rests on and its main axis (None: not a walk),
#  holds?(claims), the number shown, a note on what the setting adds to the paper's method: a text, or a
#  function of the claims' numbers)
CLAIMS = [
    ("fig3_naive_winds_up", "Fig. 3(a, c): without bounding, the desired COM diverges from the actual one", None,
     lambda c: _last(c["fig3_naive_gap_m"]) > 0.02 * _scale(c),
     lambda c: f"gap {_last(c['fig3_naive_gap_m']):.3f} m at the end",
     None),
    ("fig3_bounded_stays", "Fig. 3(b, d): with bounding, the desired COM stays at the actual one (gap <= 2 mm)", None,
     lambda c: c["fig3_bounded_max_gap_m"] <= 0.002 * _scale(c),
     lambda c: f"max gap {c['fig3_bounded_max_gap_m'] * 1e3:.2f} mm",
     None),
    ("fig3_bounded_not_still", "Fig. 3(b): with bounding, \"the robot still could not successfully stand still\" "
     f"(COM travels > {STAND_STILL_TRAVEL * 1e3:.0f} mm horizontally after 1 s, or falls)", None,
     lambda c: c["fig3_bounded_fell"] or c["fig3_bounded_xy_travel_m"] > STAND_STILL_TRAVEL * _scale(c),
     lambda c: f"COM travel {c['fig3_bounded_xy_travel_m'] * 1e3:.2f} mm after 1 s, fell {c['fig3_bounded_fell']}",
     None),
    ("fig5_attitude_fails", "Figs. 5(a)-8(a): with the feet attitude constrained, the walk fails",
     ("walk_forward_attitude", "forward"),
     lambda c: not _tracks(c, "walk_forward_attitude", "forward"),
     lambda c: _walk_text(c, "walk_forward_attitude", "forward"), None),
    ("fig5_corners_walk", "Figs. 5(b)-8(b): with the corner points, it walks "
     f"(forward {WALK_TRACKING_BAND[0]}-{WALK_TRACKING_BAND[1]} of the command)", ("walk_forward", "forward"),
     lambda c: _tracks(c, "walk_forward", "forward"), lambda c: _walk_text(c, "walk_forward", "forward"), None),
    ("fig6_8_designed_zmp_in_s", "Figs. 6-8(b): the designed ZMP inside S (clipped into S on <= 5 % of ticks)",
     ("walk_forward", "forward"), lambda c: c["zmp_outside_support_fraction"]["walk_forward"] <= 0.05,
     lambda c: f"designed ZMP clipped on {c['zmp_outside_support_fraction']['walk_forward']:.1%} of ticks", None),
    ("fig6_8_cop_in_support", "Figs. 6-8(b): the robot's own centre of pressure inside its support polygon "
     f"(>= 1 mm from its edge on >= {COP_INSIDE_MIN:.0%} of ticks; physics only)", ("walk_forward", "forward"),
     lambda c: None if c["cop_inside_fraction"]["walk_forward"] is None  # (no contact forces: n/a)
     else c["cop_inside_fraction"]["walk_forward"] >= COP_INSIDE_MIN,
     lambda c: ("no contact forces on the kinematic robot" if c["cop_inside_fraction"]["walk_forward"] is None else
                f"CoP inside on {c['cop_inside_fraction']['walk_forward']:.1%} of ticks, margin median "
                f"{c['cop_margin_median_m']['walk_forward'] * 1e3:.1f} mm"), None),
    ("stretched_knees", "walk at refz 0.30 with stretched knees (stance knee <= 3 deg on >= half the stance ticks)",
     ("walk_forward", "forward"), lambda c: (c["stretched_knee_fraction"]["walk_forward"] or 0) >= 0.5,
     lambda c: f"{(c['stretched_knee_fraction']['walk_forward'] or 0):.0%} of stance ticks", None),
    ("fig9_crouched_walks", "Fig. 9: the crouched walk (refz 0.20) walks (forward 0.8-1.2 of the command, "
     "designed ZMP clipped on <= 5 % of ticks)", ("walk_crouched", "forward"),
     lambda c: _tracks(c, "walk_crouched", "forward", (0.8, 1.2))
     and c["zmp_outside_support_fraction"]["walk_crouched"] <= 0.05,
     lambda c: f"{_walk_text(c, 'walk_crouched', 'forward')}, designed ZMP clipped "
               f"{c['zmp_outside_support_fraction']['walk_crouched']:.1%}",
     {"physics": lambda c: "with two of our additions: the COM's x-y rows at their own priority level "
                           "(ik.com_horizontal_multiplier) and the height error saturated at "
                           f"{c['walk_crouched_max_height_error_m'] * 100:.0f} cm "
                           "(controller.max_height_error); docs/paper_setting.md, docs/sweeps.md"}),
    ("backward_walks", "backward walk, similar results", ("walk_backward", "forward"),
     lambda c: _tracks(c, "walk_backward", "forward"), lambda c: _walk_text(c, "walk_backward", "forward"), None),
    ("sideward_walks", "sideward walk, similar results", ("walk_sideward", "sideward"),
     lambda c: _tracks(c, "walk_sideward", "sideward"), lambda c: _walk_text(c, "walk_sideward", "sideward"), None),
    ("turn_walks", "turning walk, similar results", ("walk_turn", "yaw"),
     lambda c: _tracks(c, "walk_turn", "yaw"), lambda c: _walk_text(c, "walk_turn", "yaw"), None),
]


def _last(d: dict) -> float:
    return list(d.values())[-1]


def claim_table(per_setting: dict[str, dict]) -> list[dict]:
    """One row per claim and setting: holds (bool; None where the setting cannot measure it), the
    measured number (text), and for a walk
    its tracking ratios per axis (heading frame) and, in physics, the measured centre of
    pressure's inside fraction and margin; ``note``: what the setting adds that the claim rests on."""
    rows = []
    for key, text, walk, holds, number, notes in CLAIMS:
        for setting, c in per_setting.items():
            held = holds(c)
            note = (notes or {}).get(setting)
            row = {"claim": key, "paper": text, "setting": setting, "holds": None if held is None else bool(held),
                   "measured": number(c),
                   "note": note(c) if callable(note) else note}
            if walk is not None:
                run, axis = walk
                row.update(walk=run, main_axis=axis, fell=c["fell"][run],
                           tracking={a: c[f"{a}_tracking_ratio"][run] for a in ("forward", "sideward", "yaw")},
                           cop_inside_fraction=c["cop_inside_fraction"][run],
                           cop_margin_median_m=c["cop_margin_median_m"][run])
            rows.append(row)
    return rows


def claims_rows_markdown(table: list[dict]) -> str:
    """The claims as a Markdown table: claim, setting, holds, the number, the walk's tracking
    (forward / sideward / yaw ratios) and the note."""
    def ratio(v):
        return "–" if v is None else f"{v:.2f}"
    lines = ["| claim | setting | holds | measured | tracking (fwd / side / yaw) | note |", "|---|---|---|---|---|---|"]
    for row in table:
        tracking = row.get("tracking")
        track = "–" if tracking is None else " / ".join(ratio(tracking[a]) for a in ("forward", "sideward", "yaw"))
        holds = "n/a" if row["holds"] is None else ("yes" if row["holds"] else "**no**")
        lines.append(f"| {row['paper']} | {SETTING_TITLES[row['setting']]} | "
                     f"{holds} | {row['measured']} | {track} | {row['note'] or ''} |")
    return "\n".join(lines) + "\n"


def claims_markdown(table: list[dict], short: bool, robot: str = "mighty", length_scale: float = 1.0,
                    overrides: tuple | list = ()) -> str:
    on = "" if robot == "mighty" else (
        f"\n\nOn {robot}: each run is the analog of mighty's (`figures.ROBOT_RUNS`), and the claims' lengths "
        f"(the gaps, the stand-still travel) are scaled by its reach over mighty's, {length_scale:.2f}; the "
        "numbers in the claims' texts are mighty's.")
    if overrides:
        on += "\n\nEvery run with " + ", ".join(f"`{o}`" for o in overrides) + " (`figures --set`)."
    return ("# The paper's claims, measured in each setting" + (" (short runs)" if short else "") + on + "\n\n"
            + claims_rows_markdown(table))


def _xy_travel_after(r: RunResult, t0: float) -> float:
    """The largest horizontal distance of the measured COM from where it was at t0 [m]."""
    t, com = r.logs["t"], r.logs["com_position"]
    k0 = min(int(np.searchsorted(t, t0)), len(t) - 1)
    return float(np.linalg.norm(com[k0:, :2] - com[k0, :2], axis=1).max())


def _gap(r: RunResult) -> np.ndarray:
    return np.linalg.norm(r.logs["desired_com"] - r.logs["actual_com"], axis=1)


def _refz(r: RunResult) -> float:
    """The run's last referential height [m] (the figures' titles and ranges)."""
    return float(r.logs["command"][-1, 3])


def fig_height(naive: RunResult, bounded: RunResult, length_scale: float = 1.0):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=False)
    refz = _refz(bounded)
    low, high = refz - 0.04 * length_scale, refz + 0.01 * length_scale  # mighty: 0.26 .. 0.31 m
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
    axes[0].set_ylim(low, max(high, float(naive.logs["desired_com"][:, 2].max()) * 1.05))
    axes[1].set_ylim(low, high)
    fig.suptitle(f"Stand at the kinematic limit (refz {refz:.2f} m): Fig. 3(c, d)")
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
    ax.set_title(f"Crouched walk, refz {_refz(r):.2f} m below reach: Fig. 9")
    fig.tight_layout()
    return fig


def _claims(runs: dict[str, RunResult], short: bool, length_scale: float = 1.0,
            crouched_max_height_error: float = 0.0) -> dict:
    naive, bounded = runs["stand_limit_naive"], runs["stand_limit"]
    att, cor = runs["walk_forward_attitude"], runs["walk_forward"]
    g_naive, t_naive = _gap(naive), naive.logs["t"]
    return {
        "fig3_naive_gap_m": {f"t={x:g}s": float(np.interp(x, t_naive, g_naive))
                             for x in (0.5, 1.0, float(t_naive[-1]))},
        "fig3_bounded_max_gap_m": float(_gap(bounded).max()),
        "fig3_bounded_max_gap_z_m": bounded.metrics["max_com_gap_z_m"],
        "fig3_bounded_fell": bounded.metrics["fell"],
        "fig3_bounded_xy_travel_m": _xy_travel_after(bounded, 1.0),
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
                       "zmp_outside_support_fraction", "fell", "forward_tracking_ratio",
                       "sideward_tracking_ratio", "yaw_tracking_ratio", "cop_inside_fraction",
                       "cop_margin_median_m")},
        "short": short,
        "length_scale": length_scale,
        # (the crouched claim's note names the robot's own height-error saturation)
        "walk_crouched_max_height_error_m": crouched_max_height_error,
    }


def _figures(runs: dict[str, RunResult], z_min_standing: float | None, setting: str, robot: str = "mighty",
             length_scale: float = 1.0) -> dict:
    naive, bounded = runs["stand_limit_naive"], runs["stand_limit"]
    att, cor = runs["walk_forward_attitude"], runs["walk_forward"]
    figures = {"fig3cd_height.png": fig_height(naive, bounded, length_scale)}
    if robot == "mighty":  # (the snapshots' camera is mighty's size, and JVRC-1's OBJs carry no normals)
        figures["fig3ab_snapshots.png"] = fig_snapshots(
            [("(a) naive", naive), ("(b) bounded", bounded)], 5, "Stand at the kinematic limit: Fig. 3(a, b)")
        figures["fig5ab_snapshots.png"] = fig_snapshots(
            [("(a) attitude", att), ("(b) corners", cor)], 6, f"Forward walk at refz {_refz(cor):.2f} m: Fig. 5(a, b)")
    figures |= {
        "fig6_x.png": fig_axis(att, cor, 0),
        "fig7_y.png": fig_axis(att, cor, 1),
        "fig8_z.png": fig_axis(att, cor, 2),
        "fig9_crouched.png": fig_crouched(runs["walk_crouched"], z_min_standing),
    }
    for name in ("walk_backward", "walk_sideward", "walk_turn"):
        scenario, overrides = ROBOT_RUNS[robot][name]
        what = load_scenario(scenario).description + (f" with {'; '.join(overrides)}" if overrides else "")
        figures[f"{name}.png"] = plot_support_com_zmp_feet(
            runs[name].logs, title=f"{name}: {what}" if robot == "mighty" else f"{name} on {robot}: {what}")
    for fig in figures.values():  # say which setting, on every figure
        if fig.get_suptitle():
            fig.suptitle(f"{fig.get_suptitle()} [{SETTING_TITLES[setting]}]", fontsize=10)
        else:
            ax = fig.axes[0]
            ax.set_title(f"{ax.get_title()} [{SETTING_TITLES[setting]}]")
    return figures


def make_figures(out_dir: str | Path, *, short: bool = False, progress: bool = False,
                 z_min_standing: float | None = None, settings: tuple[str, ...] = SETTINGS,
                 robot: str = "mighty", length_scale: float = 1.0, overrides: tuple | list = ()) -> dict:
    """Runs every scenario of `RUNS` (on ``robot``: its analogs, `ROBOT_RUNS`) in each setting,
    draws the figures into ``<setting>/``, writes claims.json (``settings``: the numbers per
    setting; ``claims``: `claim_table`; ``robot``; ``overrides`` when given) and claims.md.
    ``length_scale``: the robot's size against mighty's, which the claims' length thresholds
    scale with (`_scale`). ``overrides``: ``KEY=VALUE`` fields set in every run, after its own
    (`figures --set`).

    Returns:
        The contents of claims.json.
    """
    per_setting, figures = {}, {}
    try:
        for setting in settings:
            scenarios = {name: figure_scenario(name, short, setting, robot, overrides) for name in RUNS}
            runs = {name: run_scenario(s, progress=progress) for name, s in scenarios.items()}
            per_setting[setting] = _claims(
                runs, short, length_scale, scenarios["walk_crouched"].walking.controller.max_height_error)
            figures.update({f"{setting}/{k}": v for k, v in
                            _figures(runs, z_min_standing, setting, robot, length_scale).items()})
        table = claim_table(per_setting)
        result = {"settings": per_setting, "claims": table, "short": short, "robot": robot}
        if overrides:
            result["overrides"] = list(overrides)

        def writer(tmp: Path) -> None:
            for setting in settings:
                (tmp / setting).mkdir()
            for fname, fig in figures.items():
                fig.savefig(tmp / fname, dpi=100)
            (tmp / "claims.json").write_text(json_text(result), encoding="utf-8")
            (tmp / "claims.md").write_text(claims_markdown(table, short, robot, length_scale, overrides),
                                           encoding="utf-8")

        write_folder(out_dir, writer)
    finally:
        for fig in figures.values():
            plt.close(fig)
    return result
