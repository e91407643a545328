"""A PNG of one demo case: the field's roads, the RSUs and their ranges, what stood on the road,
the event the cloud opened, the route the ego was given and the paths the CAVs drove."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.patches import Circle

from smdt.roadnet.sumo import load_roadnet

COLOURS = {"cav-1": "tab:blue", "cav-2": "tab:orange"}


def plot_case(result: dict[str, Any], png: Path) -> None:
    net = load_roadnet(result["net"])
    fig, ax = plt.subplots(figsize=(7, 8), dpi=110)
    for i in range(net.n_links):
        xy = net.link_shape(i)
        ax.plot(xy[:, 0], xy[:, 1], color="0.82", lw=5, solid_capstyle="round", zorder=1)
    for name, (x, y) in zip(net.node_ids, net.node_xy, strict=True):
        ax.annotate(str(name), (x, y), xytext=(6, 6), textcoords="offset points",
                    fontsize=11, weight="bold")
    for rsu in result["rsus"]:
        ax.add_patch(Circle((rsu["x"], rsu["y"]), rsu["range_m"], fill=False, ls=":",
                            color="tab:purple", zorder=2))
        ax.plot(rsu["x"], rsu["y"], "^", color="tab:purple", ms=9, zorder=4)
        ax.annotate(rsu["id"], (rsu["x"], rsu["y"]), xytext=(-12, -16),
                    textcoords="offset points", color="tab:purple")
    given = result["route_given_edges"]
    for k, edge in enumerate(given):
        xy = net.link_shape(net.link(edge))
        ax.plot(xy[:, 0], xy[:, 1], color="tab:green", lw=9, alpha=0.35, zorder=2,
                label=f"route given to {result['expected']['route'] and 'ego'}: "
                      f"{result['route_given']}" if k == 0 else None)
    world = result["world"]
    for cav, rows in world["tracks"].items():
        if len(rows) > 1:
            xs, ys = [r[1] for r in rows], [r[2] for r in rows]
            ax.plot(xs, ys, "--", color=COLOURS.get(cav, "k"), lw=1.8, zorder=5,
                    label=f"{cav} driven")
            ax.plot(xs[-1], ys[-1], "s", color=COLOURS.get(cav, "k"), ms=7, zorder=6)
    if world["pedestrians"]:
        px, py = zip(*world["pedestrians"], strict=True)
        ax.plot(px, py, "o", color="tab:red", ms=5, zorder=6, label="pedestrians")
    for x, y in world["parked"]:
        ax.plot(x, y, "s", color="navy", ms=9, zorder=6, label="parked car")
    if result["event"]:
        e = result["event"]
        ax.plot(e["x"], e["y"], "*", color="gold", mec="k", ms=20, zorder=7,
                label=f"event {e['kind']} ({', '.join(e['evidence'])})")
    verdict = "pass" if result["pass"] else "FAIL"
    ax.set_title(f"Case #{result['case']}: {result['title']} ({verdict})")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    fig.tight_layout()
    fig.savefig(png)
    plt.close(fig)
