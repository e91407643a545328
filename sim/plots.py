"""PNG plots of the paper's Fig. 10 (a)-(d) from a sweep, with the baselines as extra lines,
and the paired differences on the CAV users' own trips (matplotlib, Agg backend).

Means over seeds; the DT series carry their 95 % confidence band (between-seed spread, large
because every seed is another demand and other events). The paired plot removes that spread.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.axes import Axes

from smdt.sim.config import SimConfig
from smdt.sim.metrics import mean_ci
from smdt.sim.report import PAIRS, PANELS, SERIES, paired

STYLE = {  # series label -> (colour, line style, marker)
    "DT navigation: CAV users": ("tab:blue", "-", "o"),
    "DT navigation: unconnected": ("tab:red", "-", "s"),
    "DT navigation: all": ("tab:gray", "-", "^"),
    "DT, full sensing: CAV users": ("tab:cyan", "none", "D"),
    "rerouting device: equipped": ("tab:green", "--", "v"),
    "rerouting device: all": ("tab:olive", "--", "x"),
    "static: the CAV users' trips": ("tab:purple", ":", "."),
    "static: all": ("black", ":", "+"),
}
YLABEL = {"travel": "mean travel time (s)", "encounters": "event encounters per vehicle"}
BANDS = {"DT navigation: CAV users", "DT navigation: unconnected"}


def _draw(ax: Axes, cfg: SimConfig, values: dict[tuple[str, str, str, int], list[float]],
          sweep: str, metric: str) -> None:
    for label, *_ in SERIES:
        xs = sorted(x for (s, m, lab, x) in values if (s, m, lab) == (sweep, metric, label))
        if not xs:
            continue
        stats = [mean_ci(values[(sweep, metric, label, x)]) for x in xs]
        if sweep == "users":
            xs_plot = [100.0 * x / cfg.demand.vehicles for x in xs]
        else:
            xs_plot = [float(x) for x in xs]
        colour, line, marker = STYLE[label]
        mean = [s[0] for s in stats]
        ax.plot(xs_plot, mean, color=colour, linestyle=line, marker=marker, label=label)
        if label in BANDS:
            ax.fill_between(xs_plot, [m - s[1] for m, s in zip(mean, stats, strict=True)],
                            [m + s[1] for m, s in zip(mean, stats, strict=True)],
                            color=colour, alpha=0.12, linewidth=0)
    _axes(ax, sweep, YLABEL[metric])


def _axes(ax: Axes, sweep: str, ylabel: str) -> None:
    ax.set_xlabel("CAV share P_user (%)" if sweep == "users" else "number of events E")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)


def plot_paired(cfg: SimConfig, runs: list[dict[str, Any]], out: Path) -> Path:
    """paired.png: per sweep and metric, the CAV group's mean in DT runs minus the same
    vehicles' under each baseline (and rsu+cav minus full sensing), mean ± 95 % CI."""
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.4))
    colours = ("tab:purple", "tab:green", "tab:cyan")
    for ax, (panel, (sweep, metric)) in zip(axes.flat, PANELS.items(), strict=True):
        for k, ((name, a, b), colour) in enumerate(zip(PAIRS, colours, strict=True)):
            diffs = paired(cfg, runs, metric, a, b)
            xs = sorted(x for s, x in diffs if s == sweep)
            if not xs:
                continue
            stats = [mean_ci(diffs[(sweep, x)]) for x in xs]
            scale = 100.0 / cfg.demand.vehicles if sweep == "users" else 1.0
            shift = (k - 1) * (0.6 if sweep == "users" else 0.12)  # keep error bars apart
            ax.errorbar([x * scale + shift for x in xs], [s[0] for s in stats],
                        yerr=[s[1] for s in stats], color=colour, marker="o", capsize=3,
                        label=f"CAV users' trips: {name}")
        ax.axhline(0.0, color="black", linewidth=0.8)
        _axes(ax, sweep, f"difference in {YLABEL[metric]}")
        ax.set_title(f"({panel}) paired, same vehicles and events")
    if axes.flat[0].get_legend_handles_labels()[0]:
        axes.flat[0].legend(fontsize=8)
    fig.tight_layout()
    path = out / "paired.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def plot_panels(cfg: SimConfig, values: dict[tuple[str, str, str, int], list[float]],
                out: Path) -> list[Path]:
    """fig10a.png ... fig10d.png, and all four in fig10.png."""
    sw = cfg.sweep
    titles = {"users": f"E = {sw.events_at}",
              "events": f"P_user = {100 * sw.users_at / cfg.demand.vehicles:.1f} %"}
    paths = []
    for panel, (sweep, metric) in PANELS.items():
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        _draw(ax, cfg, values, sweep, metric)
        ax.set_title(f"({panel}) {titles[sweep]}")
        ax.legend(fontsize=7)
        fig.tight_layout()
        paths.append(out / f"fig10{panel}.png")
        fig.savefig(paths[-1], dpi=110)
        plt.close(fig)
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.8))
    for ax, (panel, (sweep, metric)) in zip(axes.flat, PANELS.items(), strict=True):
        _draw(ax, cfg, values, sweep, metric)
        ax.set_title(f"({panel}) {titles[sweep]}")
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    paths.append(out / "fig10.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths
