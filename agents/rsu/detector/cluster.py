"""Clustering of non-ground points: connected components of occupied squares of a ground grid,
joined further by any extra links between points."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

Array = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True, slots=True)
class Clusters:
    """Points grouped by cluster: `order` lists point indices cluster by cluster, cluster k
    owning order[starts[k] : starts[k] + counts[k]]."""

    order: IntArray
    starts: IntArray
    counts: IntArray

    def __len__(self) -> int:
        return int(self.counts.shape[0])

    @property
    def member_cluster(self) -> IntArray:
        """Cluster index of each entry of `order`."""
        return np.repeat(np.arange(len(self), dtype=np.int64), self.counts)


def label_cells(x: Array, y: Array, cell: float, reach: int = 1) -> tuple[IntArray, int]:
    """Label points (ground positions x, y) by connected components of the occupied
    `cell`-sized grid squares, two squares being connected when at most `reach` squares
    apart in x and y (reach 1 is 8-connectivity). Work grows with occupied squares, not
    with the area covered."""
    if x.shape[0] == 0:
        return np.empty(0, np.int64), 0
    i = np.floor(x / cell).astype(np.int64)
    j = np.floor(y / cell).astype(np.int64)
    i -= i.min() - reach
    j -= j.min() - reach
    width = int(j.max()) + reach + 1
    key = i * width + j
    # 32-bit keys sort faster; they fit unless the points span tens of kilometres.
    if int(key.max()) < np.iinfo(np.int32).max:
        key = key.astype(np.int32)
    cells, point_cell = np.unique(key, return_inverse=True)
    ids = np.arange(cells.shape[0])
    rows, cols = [ids], [ids]
    # Half of the neighbourhood suffices: the graph is read as undirected.
    offsets = [(di, dj) for di in range(reach + 1) for dj in range(-reach, reach + 1)]
    for di, dj in offsets:
        if di == 0 and dj <= 0:
            continue
        wanted = cells + (di * width + dj)
        pos = np.minimum(np.searchsorted(cells, wanted), cells.shape[0] - 1)
        hit = cells[pos] == wanted
        rows.append(ids[hit])
        cols.append(pos[hit])
    r, c = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(r.shape[0], np.int8), (r, c)), shape=(cells.size, cells.size))
    n, cell_label = connected_components(graph, directed=False)
    return cell_label[point_cell].astype(np.int64), int(n)


def merge_linked(labels: IntArray, n_labels: int, a: IntArray, b: IntArray) -> tuple[IntArray, int]:
    """Join the components of points a[i] and b[i] for every i (e.g. range-image links)."""
    la, lb = labels[a], labels[b]
    apart = la != lb
    la, lb = la[apart], lb[apart]
    graph = coo_matrix((np.ones(la.shape[0], np.int8), (la, lb)), shape=(n_labels, n_labels))
    n, joined = connected_components(graph, directed=False)
    return joined[labels].astype(np.int64), int(n)


def label_top(labels: IntArray, n_labels: int, height: Array) -> Array:
    """Height of the highest point of each label."""
    top = np.full(n_labels, -np.inf)
    np.maximum.at(top, labels, height)
    return top


def label_bounds(
    labels: IntArray, n_labels: int, x: Array, y: Array
) -> tuple[Array, Array, Array, Array]:
    """Per label: lowest x, highest x, lowest y, highest y (inf, -inf for empty labels)."""
    lo_x, hi_x = np.full(n_labels, np.inf), np.full(n_labels, -np.inf)
    lo_y, hi_y = lo_x.copy(), hi_x.copy()
    np.minimum.at(lo_x, labels, x)
    np.maximum.at(hi_x, labels, x)
    np.minimum.at(lo_y, labels, y)
    np.maximum.at(hi_y, labels, y)
    return lo_x, hi_x, lo_y, hi_y


def label_spans(labels: IntArray, n_labels: int, x: Array, y: Array) -> Array:
    """Per label: the longer side of its axis-aligned bounds (never more than the longer
    side of any rectangle around it)."""
    lo_x, hi_x, lo_y, hi_y = label_bounds(labels, n_labels, x, y)
    return np.maximum(hi_x - lo_x, hi_y - lo_y)


def join_roofs(
    labels: IntArray,
    n_labels: int,
    points: tuple[Array, Array, Array],
    links: tuple[IntArray, IntArray],
    *,
    top_band: float,
    max_union: float,
) -> tuple[IntArray, int]:
    """Join fragments along flat links (points x, y, height; link ends a, b) that meet at
    the top of both fragments, when both together span at most `max_union` (m) along x
    and y.

    A flat link between two roof stripes, or a body's top edge and its roof, joins the tops
    of both; a beam that grazed past one body and hit another lower down does not. Two
    cars of one height queued nose to tail look like one roof; their union is too long for
    one car, which is what the span limit catches.
    """
    x, y, height = points
    a, b = links
    top = label_top(labels, n_labels, height) - top_band
    la, lb = labels[a], labels[b]
    ok = (height[a] >= top[la]) & (height[b] >= top[lb]) & (la != lb)
    if not ok.any():
        return labels, n_labels
    pairs = np.unique(np.column_stack((la[ok], lb[ok])), axis=0)
    involved = np.isin(labels, pairs)
    bounds = label_bounds(labels[involved], n_labels, x[involved], y[involved])
    return _join_within_span(labels, n_labels, pairs, bounds, max_union)


def _join_within_span(
    labels: IntArray,
    n_labels: int,
    pairs: IntArray,
    bounds: tuple[Array, Array, Array, Array],
    max_union: float,
) -> tuple[IntArray, int]:
    """Union-find over label pairs, tightest first, refusing any join whose merged bounds
    would span more than `max_union`: a limit on chains too, not only on pairs."""
    lo_x, hi_x, lo_y, hi_y = (b.copy() for b in bounds)
    p, q = pairs[:, 0], pairs[:, 1]
    span = np.maximum(
        np.maximum(hi_x[p], hi_x[q]) - np.minimum(lo_x[p], lo_x[q]),
        np.maximum(hi_y[p], hi_y[q]) - np.minimum(lo_y[p], lo_y[q]),
    )
    parent = np.arange(n_labels)

    def root(k: int) -> int:
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = int(parent[k])
        return k

    for i in np.argsort(span):
        if span[i] > max_union:
            break
        a, b = root(int(p[i])), root(int(q[i]))
        if a == b:
            continue
        nx0, nx1 = min(lo_x[a], lo_x[b]), max(hi_x[a], hi_x[b])
        ny0, ny1 = min(lo_y[a], lo_y[b]), max(hi_y[a], hi_y[b])
        if max(nx1 - nx0, ny1 - ny0) > max_union:
            continue
        parent[b] = a
        lo_x[a], hi_x[a], lo_y[a], hi_y[a] = nx0, nx1, ny0, ny1
    roots = np.array([root(k) for k in range(n_labels)]) if n_labels else parent
    _, joined = np.unique(roots, return_inverse=True)
    return joined[labels].astype(np.int64), int(joined.max(initial=-1)) + 1


def group(labels: IntArray, n_labels: int, min_points: int, max_points: int) -> Clusters:
    """Group points by label, keeping labels with min_points..max_points members."""
    counts = np.bincount(labels, minlength=n_labels)
    keep = (counts >= min_points) & (counts <= max_points)
    new_id = np.full(n_labels, -1, np.int64)
    new_id[keep] = np.arange(np.count_nonzero(keep))
    point_new = new_id[labels]
    members = np.flatnonzero(point_new >= 0)
    order = members[np.argsort(point_new[members], kind="stable")]
    kept_counts = counts[keep].astype(np.int64)
    starts = np.cumsum(kept_counts) - kept_counts
    return Clusters(order, starts, kept_counts)
