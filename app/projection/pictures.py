"""Pictures of a projection (matplotlib, Agg): a top-down map of the scene after the run with the
robot's path, where each object ended up and where the robot collided; and a Gantt chart of the
task log (what the robot did when, failures in red, unexpected events marked).
"""
from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon, Rectangle  # noqa: E402

from app.projection import furniture as fz  # noqa: E402
from app.projection.layout import load_layout  # noqa: E402
from app.projection.robot import load_robot  # noqa: E402
from app.projection.shapes2d import Rect  # noqa: E402

KIND_COLORS = {"navigate": "#4C72B0", "perceive": "#8172B3", "pick-up": "#55A868", "put-down": "#64B5CD",
               "open": "#CCB974", "close": "#C49C54", "turn-on": "#DD8452", "turn-off": "#DD8452",
               "fill": "#937860", "pour": "#937860", "stir": "#937860", "flip": "#937860", "wait": "#BBBBBB"}
OBJECT_COLORS = [matplotlib.colormaps["tab20"](i) for i in range(20)]


def _poly(ax, rect: Rect, **kw) -> None:
    ax.add_patch(Polygon(rect.corners(), closed=True, **kw))


def _scene(ax, result, layout, color_of, labels: bool) -> set[str]:
    """Walls, furniture (pushed chairs highlighted, doors in their final state) and the objects
    where they ended up; returns the ids of the objects that moved."""
    spec = layout.spec
    for w in spec.walls:
        part, x, y, yaw = fz.wall_part(w)
        _poly(ax, Rect(x, y, part.half[0], part.half[1], yaw), color="#444444")
    for f in spec.furniture:
        if f.movable and f.id in result.furniture_poses:
            fx, fy, fyaw = result.furniture_poses[f.id]
            _poly(ax, fz.footprint(f), fill=False, ec="#999999", ls=":", lw=1)     # where the map has it
            moved = math.dist((fx, fy), f.center) > 0.01
            _poly(ax, Rect(fx, fy, f.size[0] / 2, f.size[1] / 2, fyaw), fc="#F4D3A1" if moved else "#EFE6D2",
                  ec="#B07B2C" if moved else "#A89F8A", lw=1.2, alpha=0.7)
        else:
            _poly(ax, fz.footprint(f), fc="#E6E6E6" if f.kind != "table" else "#F2EBDD", ec="#888888", lw=1)
            if labels:
                ax.text(f.center[0], f.center[1] + (0.0 if f.kind == "table" else -0.05),
                        f.id.replace("-", "\n", 1) if f.kind != "table" else f.id, ha="center", va="center",
                        fontsize=7 if f.kind != "table" else 8, color="#555555")
        door = fz.moving_footprint(f, result.open_state.get(f.id, False))
        if door is not None:
            _poly(ax, door, fc="#C9A66B", ec="#7A5A2A", lw=1)
    moved_any = set()
    for oid, o in sorted(layout.objects.items(), key=lambda kv: (kv[1].pose[2], kv[0])):
        x, y, z, yaw = result.final_poses.get(oid, o.pose)
        sx, sy, _ = o.geom.size
        col = color_of[o.cls]
        if o.geom.primitive == "cylinder":
            ax.add_patch(Circle((x, y), max(sx, sy) / 2, fc=col, ec="black", lw=0.5, alpha=0.85, zorder=3 + z))
        else:
            _poly(ax, Rect(x, y, sx / 2, sy / 2, yaw), fc=col, ec="black", lw=0.5, alpha=0.85, zorder=3 + z)
        if math.dist((x, y), o.pose[:2]) > 0.05:
            moved_any.add(oid)
            if labels:
                ax.annotate("", xy=(x, y), xytext=o.pose[:2], zorder=2,
                            arrowprops=dict(arrowstyle="->", color=col, lw=0.5, alpha=0.35))
    return moved_any


def top_down_png(result, path: str | Path, title: str | None = None) -> Path:
    """The scene after the projection: furniture, final object poses, the robot's path, collisions,
    and a close-up of the dining table (what the place settings look like)."""
    layout = load_layout(result.scene)
    robot = load_robot()
    spec = layout.spec
    x0, y0, x1, y1 = spec.bounds
    fig = plt.figure(figsize=(15, 7.2), dpi=100)
    grid = fig.add_gridspec(2, 2, width_ratios=[3.0, 1.25], height_ratios=[1.15, 1.0])
    ax, inset, key = fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])
    classes = sorted({o.cls for o in layout.objects.values()})
    color_of = {c: OBJECT_COLORS[i % len(OBJECT_COLORS)] for i, c in enumerate(classes)}
    moved_any = _scene(ax, result, layout, color_of, labels=True)
    path_pts = result.trace.robot_path
    if path_pts:
        xs, ys = [p[1] for p in path_pts], [p[2] for p in path_pts]
        sc = ax.scatter(xs, ys, c=[p[0] for p in path_pts], cmap="viridis", s=4, zorder=4)
        ax.plot(xs, ys, color="#4C72B0", lw=0.6, alpha=0.5, zorder=4)
        cb = fig.colorbar(sc, ax=ax, fraction=0.025, pad=0.01)
        cb.set_label("projected time (s)")
        for px, py, pyaw, style in ((*spec.robot_start, "start"), (*result.robot_pose, "end")):
            _poly(ax, Rect(px, py, robot.half, robot.half, pyaw), fill=False, ec="#2F4B7C", lw=1.2,
                  ls="--" if style == "start" else "-", zorder=5)
            ax.text(px, py, style, ha="center", va="center", fontsize=7, color="#2F4B7C", zorder=5)
    hits = result.trace.occurs("Collision(robot, ?x)")
    for m in hits:
        near = min(path_pts, key=lambda p: abs(p[0] - m.item.time)) if path_pts else None
        if near:
            ax.plot(near[1], near[2], marker="X", color="#D62728", ms=9, zorder=6)
    table = spec.furniture_by_id(spec.dining_table)
    tx0, ty0, tx1, ty1 = fz.footprint(table).bounds()
    pad = 0.25
    _scene(inset, result, layout, color_of, labels=False)
    inset.set_xlim(tx0 - pad, tx1 + pad)
    inset.set_ylim(ty0 - pad, ty1 + pad)
    inset.set_aspect("equal")
    inset.set_xticks([])
    inset.set_yticks([])
    inset.set_title(f"close-up: the {spec.dining_table} after the run", fontsize=9)
    for seat in spec.seats_of():
        c = spec.furniture_by_id(seat.chair).center
        inset.text(c[0], c[1], seat.name, fontsize=8, ha="center", va="center", color="#7A5A2A", clip_on=True)
    handles = [plt.Line2D([], [], marker="o", ls="", color=color_of[c], label=c) for c in classes]
    handles.append(plt.Line2D([], [], marker="X", ls="", color="#D62728", label=f"robot collision ({len(hits)})"))
    handles.append(Rectangle((0, 0), 1, 1, fc="#F4D3A1", ec="#B07B2C", label="furniture pushed"))
    key.axis("off")
    key.legend(handles=handles, loc="upper center", ncol=2, fontsize=8, frameon=False)
    ax.set_xlim(x0 - 0.2, x1 + 0.2)
    ax.set_ylim(y0 - 0.2, y1 + 0.2)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or f"{result.scene}: {result.outcome}, {result.duration:.1f} s projected, "
                          f"{len(moved_any)} objects moved, {len(hits)} collisions", fontsize=10)
    fig.tight_layout()
    out = Path(path)
    fig.savefig(out)
    plt.close(fig)
    return out


def gantt_png(result, path: str | Path, title: str | None = None) -> Path:
    """The task log as a Gantt chart: one row per action kind, trips on top, unexpected events."""
    tasks = result.trace.tasks
    prims = [t for t in tasks if t.kind in KIND_COLORS]
    kinds = [k for k in KIND_COLORS if any(t.kind == k for t in prims)]
    trips = [t for t in tasks if t.kind == "goal" and t.label.startswith(("set(", "transport("))]
    rows = ["trips"] + kinds + ["unexpected"]
    fig, ax = plt.subplots(figsize=(13, 0.45 * len(rows) + 1.8), dpi=110)
    ypos = {r: len(rows) - 1 - i for i, r in enumerate(rows)}
    for i, t in enumerate(trips):
        ax.barh(ypos["trips"], t.end - t.start, left=t.start, height=0.7,
                color="#D9E4F0" if i % 2 == 0 else "#B9CDE5", ec="#6C8EBF", lw=0.5)
        if t.end - t.start > result.duration / 60:
            ax.text((t.start + t.end) / 2, ypos["trips"], t.label.split("(")[-1].rstrip(")"), ha="center",
                    va="center", fontsize=5.5, rotation=90 if len(trips) > 12 else 0)
    for t in prims:
        failed = t.outcome == "failed"
        ax.barh(ypos[t.kind], max(t.end - t.start, result.duration / 800), left=t.start, height=0.6,
                color="#D62728" if failed else KIND_COLORS[t.kind], ec="black" if failed else "none", lw=0.6)
    unexpected = result.trace.unexpected_events()
    ax.scatter([e.time for e in unexpected], [ypos["unexpected"]] * len(unexpected), marker="|", s=120,
               color="#D62728", label="unexpected event")
    ax.set_yticks([ypos[r] for r in rows])
    ax.set_yticklabels(rows)
    ax.set_xlabel("projected time (s)")
    ax.set_xlim(0, max(result.duration, 1.0) * 1.01)
    ax.grid(axis="x", color="#EEEEEE")
    ax.set_axisbelow(True)
    fails = [t for t in prims if t.outcome == "failed"]
    ax.set_title(title or f"task log ({result.scene}): {len(prims)} actions, {len(fails)} failed, "
                          f"{len(unexpected)} unexpected events, {result.duration:.1f} s", fontsize=10)
    fig.tight_layout()
    out = Path(path)
    fig.savefig(out)
    plt.close(fig)
    return out
