"""Routes of many users as one CSR (`links[ptr[i]:ptr[i + 1]]`): building, merging, reversing,
reading them off predecessor arrays, and their weights."""

from __future__ import annotations

import numpy as np

from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning


def ranges(start: np.ndarray, count: np.ndarray) -> np.ndarray:
    """Concatenation of arange(start[i], start[i] + count[i])."""
    ends = np.cumsum(count)
    return np.arange(int(ends[-1]) if ends.size else 0) - np.repeat(ends - count - start, count)


def empty(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.zeros(n + 1, dtype=np.int64), np.zeros(0, dtype=np.int64)


def select(ptr: np.ndarray, links: np.ndarray, keep: np.ndarray
           ) -> tuple[np.ndarray, np.ndarray]:
    """The routes of the users where `keep` (bool per user) holds, in order."""
    lengths = np.diff(ptr)
    return (np.concatenate(([0], np.cumsum(lengths[keep]))),
            links[np.repeat(keep, lengths)])


def merge(n: int, parts: list[tuple[np.ndarray, np.ndarray, np.ndarray]]
          ) -> tuple[np.ndarray, np.ndarray]:
    """Per-part routes (users, ptr, links) into one CSR ordered by user (others empty)."""
    lengths = np.zeros(n, dtype=np.int64)
    for users, ptr, _ in parts:
        lengths[users] = np.diff(ptr)
    out_ptr = np.concatenate(([0], np.cumsum(lengths)))
    out = np.empty(int(out_ptr[-1]), dtype=np.int64)
    for users, ptr, links in parts:
        out[ranges(out_ptr[users], np.diff(ptr))] = links
    return out_ptr, out


def concat(pieces: list[tuple[np.ndarray, np.ndarray]]) -> tuple[np.ndarray, np.ndarray]:
    """Route i of the result: route i of each piece, one after the other."""
    lengths = np.sum([np.diff(p) for p, _ in pieces], axis=0)
    out_ptr = np.concatenate(([0], np.cumsum(lengths)))
    out = np.empty(int(out_ptr[-1]), dtype=np.int64)
    at = out_ptr[:-1].copy()
    for ptr, links in pieces:
        step = np.diff(ptr)
        out[ranges(at, step)] = links
        at += step
    return out_ptr, out


def reverse(ptr: np.ndarray, links: np.ndarray) -> np.ndarray:
    """Each route backwards."""
    seg = np.repeat(np.arange(ptr.size - 1), np.diff(ptr))
    return links[ptr[seg + 1] - 1 - (np.arange(links.size) - ptr[seg])]


def walk(pred: np.ndarray, start: np.ndarray, stop: np.ndarray, row: np.ndarray | None = None,
         *, tuning: Tuning = Tuning()) -> tuple[np.ndarray, np.ndarray]:
    """Paths start -> stop following predecessors, as CSR in that order. `pred` is one array
    (pred[stop] == stop) or, with `row`, one row per tree (path i follows pred[row[i]], and
    pred[row[i], stop[i]] == stop[i])."""
    if start.size <= tuning.py_walk_users:  # a memoryview reads a cell as a Python int
        flat = memoryview(np.ascontiguousarray(pred).reshape(-1))
        base = [0] * start.size if row is None else (row * pred.shape[-1]).tolist()
        out: list[int] = []
        ptr = [0]
        for at, a, b in zip(base, start.tolist(), stop.tolist(), strict=True):
            cur = a
            out.append(cur)
            while cur != b:
                cur = flat[at + cur]
                out.append(cur)
            ptr.append(len(out))
        return np.array(ptr, dtype=np.int64), np.array(out, dtype=np.int64)
    steps = [start]
    cur = start
    while not np.array_equal(cur, stop):
        cur = pred[cur] if row is None else pred[row, cur]
        steps.append(cur)
    table = np.column_stack(steps)
    # each row ends with its stop repeated: keep up to the first of those
    first = np.argmax(table == stop[:, None], axis=1)
    mask = np.arange(table.shape[1]) <= first[:, None]
    return np.concatenate(([0], np.cumsum(mask.sum(axis=1)))), table[mask].astype(np.int64)


def route_weights(graph: LinkGraph, weights: np.ndarray, ptr: np.ndarray, links: np.ndarray
                  ) -> np.ndarray:
    """Sum of connection weights along each route (inf where a step is no connection)."""
    n = ptr.size - 1
    seg = np.repeat(np.arange(n), np.diff(ptr))
    step = np.flatnonzero(seg[1:] == seg[:-1]) if links.size > 1 else np.zeros(0, np.int64)
    conn = graph.conn_index(links[step], links[step + 1])
    w = np.where(conn >= 0, weights[np.maximum(conn, 0)], np.inf)
    return np.bincount(seg[step + 1], weights=w, minlength=n) if n else np.zeros(0)
