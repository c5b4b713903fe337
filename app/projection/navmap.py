"""Path planning on the robot's belief map: an occupancy grid, A*, and line-of-sight smoothing.

The grid stores, per cell centre, the exact distance to the nearest believed obstacle (computed
with numpy from the obstacle rectangles); a cell is free when the base's inscribed circle fits.
Grids and paths are cached per obstacle set, so the many projections of a planning request share
them (the cache lives in each worker process).
"""
from __future__ import annotations

import heapq
import math
from functools import lru_cache

import numpy as np

from app.projection.shapes2d import Rect, intersects

RESOLUTION = 0.1
CLEARANCE = 0.02      # beyond the inscribed radius the planner keeps from believed obstacles
SOFT = 0.9            # m from obstacles within which a cell costs extra (assumption, like a costmap inflation)
SOFT_WEIGHT = 4.0     # extra cost per cell step per metre inside SOFT
SQRT2 = math.sqrt(2.0)


class Grid:
    def __init__(self, bounds: tuple[float, float, float, float], obstacles: tuple[tuple[str, Rect], ...],
                 inflation: float) -> None:
        x0, y0, x1, y1 = bounds
        self.x0, self.y0 = x0, y0
        self.nx = int(math.ceil((x1 - x0) / RESOLUTION))
        self.ny = int(math.ceil((y1 - y0) / RESOLUTION))
        xs = x0 + (np.arange(self.nx) + 0.5) * RESOLUTION
        ys = y0 + (np.arange(self.ny) + 0.5) * RESOLUTION
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        dist = np.full(gx.shape, np.inf)
        for _, r in obstacles:
            c, s = math.cos(r.yaw), math.sin(r.yaw)
            dx, dy = gx - r.cx, gy - r.cy
            lx, ly = np.abs(c * dx + s * dy) - r.hx, np.abs(-s * dx + c * dy) - r.hy
            d = np.hypot(np.maximum(lx, 0), np.maximum(ly, 0)) + np.minimum(np.maximum(lx, ly), 0)
            np.minimum(dist, d, out=dist)
        self.dist = dist
        self.free = (dist >= inflation).ravel().tolist()
        self.penalty = (np.maximum(SOFT - dist, 0.0) * SOFT_WEIGHT).ravel().tolist()
        self.obstacles = obstacles

    def cell(self, x: float, y: float) -> tuple[int, int]:
        i = min(max(int((x - self.x0) / RESOLUTION), 0), self.nx - 1)
        j = min(max(int((y - self.y0) / RESOLUTION), 0), self.ny - 1)
        return i, j

    def center(self, i: int, j: int) -> tuple[float, float]:
        return self.x0 + (i + 0.5) * RESOLUTION, self.y0 + (j + 0.5) * RESOLUTION

    def is_free(self, i: int, j: int) -> bool:
        return 0 <= i < self.nx and 0 <= j < self.ny and self.free[i * self.ny + j]

    def nearest_free(self, i: int, j: int, max_r: int = 6) -> tuple[int, int] | None:
        if self.is_free(i, j):
            return i, j
        best = None
        for r in range(1, max_r + 1):
            for di in range(-r, r + 1):
                for dj in (-r, r) if abs(di) != r else range(-r, r + 1):
                    if self.is_free(i + di, j + dj):
                        d = di * di + dj * dj
                        if best is None or d < best[0]:
                            best = (d, (i + di, j + dj))
            if best:
                return best[1]
        return None

    def line_free(self, a: tuple[float, float], b: tuple[float, float], keep_soft: bool = False,
                  skip: float = 0.0) -> bool:
        """Every cell on the segment is free (and, with ``keep_soft``, no nearer to obstacles than
        the segment's ends or :data:`SOFT`, so shortcuts do not undo the soft inflation)."""
        n = max(2, int(math.dist(a, b) / (RESOLUTION * 0.5)) + 1)
        da, db = self.dist[self.cell(*a)], self.dist[self.cell(*b)]
        length = math.dist(a, b)
        for k in range(n + 1):
            t = k / n
            if t * length < skip:                 # the start itself may be a tight spot
                continue
            i, j = self.cell(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
            if not self.is_free(i, j):
                return False
            if keep_soft and self.dist[i, j] < min(SOFT, (1 - t) * da + t * db) - 0.05:
                return False
        return True

    def astar(self, start: tuple[int, int], goal: tuple[int, int]) -> list[tuple[int, int]] | None:
        ny, free, penalty = self.ny, self.free, self.penalty
        s, g = start[0] * ny + start[1], goal[0] * ny + goal[1]
        gi, gj = goal

        def h(k: int) -> float:
            di, dj = abs(k // ny - gi), abs(k % ny - gj)
            return (di + dj) + (SQRT2 - 2) * min(di, dj)

        open_ = [(h(s), 0.0, s)]
        best = {s: 0.0}
        parent = {s: -1}
        steps = ((1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
                 (1, 1, SQRT2), (1, -1, SQRT2), (-1, 1, SQRT2), (-1, -1, SQRT2))
        while open_:
            _, cost, k = heapq.heappop(open_)
            if k == g:
                path = []
                while k != -1:
                    path.append((k // ny, k % ny))
                    k = parent[k]
                return path[::-1]
            if cost > best.get(k, math.inf):
                continue
            i, j = divmod(k, ny)
            for di, dj, w in steps:
                ni, nj = i + di, j + dj
                if not (0 <= ni < self.nx and 0 <= nj < ny):
                    continue
                nk = ni * ny + nj
                if not free[nk] or (di and dj and not (free[i * ny + nj] and free[ni * ny + j])):
                    continue
                nc = cost + w * (1.0 + penalty[nk])
                if nc < best.get(nk, math.inf):
                    best[nk] = nc
                    parent[nk] = k
                    heapq.heappush(open_, (nc + h(nk), nc, nk))
        return None


@lru_cache(maxsize=16)
def grid_for(bounds: tuple[float, float, float, float], obstacles: tuple[tuple[str, Rect], ...],
             inflation: float) -> Grid:
    return Grid(bounds, obstacles, inflation)


@lru_cache(maxsize=4096)
def _plan_cells(grid: Grid, start: tuple[int, int], goal: tuple[int, int]) -> tuple | None:
    path = grid.astar(start, goal)
    if path is None:
        return None
    pts = [grid.center(i, j) for i, j in path]
    out = [pts[0]]
    k = 0
    while k < len(pts) - 1:                      # greedy line-of-sight shortcuts
        nxt = len(pts) - 1
        while nxt > k + 1 and not grid.line_free(pts[k], pts[nxt], keep_soft=True):
            nxt -= 1
        out.append(pts[nxt])
        k = nxt
    return tuple(out)


def plan_path(grid: Grid, start: tuple[float, float], goal: tuple[float, float]) -> list[tuple[float, float]] | None:
    """Waypoints from ``start`` to ``goal`` (both exact), or None when the belief map has no way."""
    s = grid.nearest_free(*grid.cell(*start))
    g = grid.nearest_free(*grid.cell(*goal))
    if s is None or g is None:
        return None
    cells = _plan_cells(grid, s, g)
    if cells is None:
        return None
    pts = [start] + list(cells[1:-1]) + [goal] if len(cells) > 1 else [start, goal]
    # drop a first/last grid point that only doubles back to the exact start/goal
    return [p for k, p in enumerate(pts) if k in (0, len(pts) - 1) or math.dist(p, pts[k - 1]) > 1e-9]


def footprint_free(rect: Rect, obstacles: tuple[tuple[str, Rect], ...], margin: float = 0.01) -> bool:
    """Exact test: the base's footprint at a pose touches no believed obstacle."""
    grown = rect.grown(margin)
    bx0, by0, bx1, by1 = grown.bounds()
    for _, r in obstacles:
        ox0, oy0, ox1, oy1 = r.bounds()
        if ox0 > bx1 or ox1 < bx0 or oy0 > by1 or oy1 < by0:
            continue
        if intersects(grown, r):
            return False
    return True


def clearance(obstacles: tuple[tuple[str, Rect], ...], x: float, y: float) -> float:
    """Exact distance from a point to the nearest believed obstacle."""
    best = math.inf
    for _, r in obstacles:
        lx, ly = r.to_local(x, y)
        qx, qy = abs(lx) - r.hx, abs(ly) - r.hy
        best = min(best, math.hypot(max(qx, 0.0), max(qy, 0.0)) + min(max(qx, qy), 0.0))
    return best
