"""Object fusion: reports from several sources (RSUs, CAVs, CAVs' own poses) become DT objects.

Each step, reports younger than fusion_window_s are moved to the step time with their own
velocity and gated against the DT objects (also moved to the step time): the nearest object of a
compatible class within fusion_gate_m takes the report (one report per source and object;
the nearest wins). Reports left over are clustered among themselves (different sources,
compatible class, within the gate) into new objects. A CAV's own pose is the authority for its
DT object: other sources' reports of that CAV fuse into it instead of counting it twice.
Objects not reported for object_ttl_s expire.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from smdt.messages import Label

# class groups for gating: 0 = unknown (compatible with every group)
_GROUP = np.zeros(256, dtype=np.int8)
_GROUP[[Label.CAR, Label.TRUCK, Label.BUS, Label.TRAILER, Label.MOTORCYCLE]] = 1
_GROUP[Label.BICYCLE] = 2
_GROUP[Label.PEDESTRIAN] = 3
_GROUP[[Label.ANIMAL, Label.HAZARD, Label.OVER_DRIVABLE, Label.UNDER_DRIVABLE]] = 4
COLUMNS = ("x", "y", "yaw", "vx", "vy", "length", "width")


def compatible(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    ga, gb = _GROUP[a], _GROUP[b]
    return (ga == gb) | (ga == 0) | (gb == 0)


@dataclass
class Reports:
    """A batch of object reports: one row per object, `own` >= 0 marks a CAV's own pose."""

    src: np.ndarray  # (n,) int64 source index
    t: np.ndarray  # (n,) float64 time of the report (engine clock)
    values: np.ndarray  # (n, 7) float64 columns COLUMNS
    label: np.ndarray  # (n,) int64 Autoware label
    own: np.ndarray  # (n,) int64: the CAV's source index for its own pose, else -1

    @staticmethod
    def empty() -> Reports:
        return Reports(np.zeros(0, np.int64), np.zeros(0), np.zeros((0, 7)),
                       np.zeros(0, np.int64), np.zeros(0, np.int64))

    @staticmethod
    def concat(parts: list[Reports]) -> Reports:
        if not parts:
            return Reports.empty()
        return Reports(*(np.concatenate([getattr(p, f) for p in parts])
                         for f in ("src", "t", "values", "label", "own")))

    def __len__(self) -> int:
        return self.src.size


@dataclass
class Objects:
    """The fused DT objects as columns."""

    dt_id: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    values: np.ndarray = field(default_factory=lambda: np.zeros((0, 7)))
    label: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    own: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))
    first_seen: np.ndarray = field(default_factory=lambda: np.zeros(0))
    last_seen: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __len__(self) -> int:
        return self.dt_id.size

    def take(self, keep: np.ndarray) -> Objects:
        return Objects(*(getattr(self, f)[keep] for f in
                         ("dt_id", "values", "label", "own", "first_seen", "last_seen")))

    @property
    def xy(self) -> np.ndarray:
        return self.values[:, :2]

    @property
    def speed(self) -> np.ndarray:
        return np.hypot(self.values[:, 3], self.values[:, 4])


def _moved(values: np.ndarray, dt: np.ndarray) -> np.ndarray:
    return values[:, :2] + values[:, 3:5] * dt[:, None]


class Fusion:
    """The DT's object layer; `step(reports, now)` fuses a batch and expires silent objects."""

    def __init__(self, gate_m: float, window_s: float, ttl_s: float) -> None:
        self.gate_m, self.window_s, self.ttl_s = gate_m, window_s, ttl_s
        self.objects = Objects()
        self._ids = itertools.count(1)
        # provenance: (object id, source index, last time that source reported the object)
        self.prov_obj = np.zeros(0, np.int64)
        self.prov_src = np.zeros(0, np.int64)
        self.prov_t = np.zeros(0)
        self._new_prov: list[tuple[np.ndarray, np.ndarray]] = []

    def step(self, reports: Reports, now: float) -> None:
        objs = self.objects.take(now - self.objects.last_seen <= self.ttl_s)
        fresh = now - reports.t <= self.window_s
        rep = Reports(*(getattr(reports, f)[fresh] for f in
                        ("src", "t", "values", "label", "own")))
        rep_xy = _moved(rep.values, np.clip(now - rep.t, 0, self.window_s))
        obj_xy = _moved(objs.values, np.clip(now - objs.last_seen, 0, self.window_s))
        match = np.full(len(rep), -1, dtype=np.int64)
        self._match_own(objs, rep, rep_xy, obj_xy, match)
        self._match_gate(objs, rep, rep_xy, obj_xy, match)
        objs = self._update(objs, rep, rep_xy, match, now)
        self.objects = self._new_objects(objs, rep, rep_xy, match, now)
        self._absorb()
        self._merge_provenance(now)

    def _absorb(self) -> None:
        """Unowned objects within the gate of a CAV's own object (compatible class) are that
        CAV as others saw it, e.g. an RSU's track made before the CAV's first pose came: they
        merge into it, provenance and all, so a waiting CAV is never also a standing stranger."""
        objs = self.objects
        owned, free = np.flatnonzero(objs.own >= 0), np.flatnonzero(objs.own < 0)
        if not owned.size or not free.size:
            return
        d, j = cKDTree(objs.xy[owned]).query(objs.xy[free], distance_upper_bound=self.gate_m)
        hit = np.isfinite(d)
        hit[hit] = compatible(objs.label[free[hit]], objs.label[owned[j[hit]]])
        if not hit.any():
            return
        gone, into = objs.dt_id[free[hit]], objs.dt_id[owned[j[hit]]]
        order = np.argsort(gone)
        gone, into = gone[order], into[order]

        def remap(ids: np.ndarray) -> np.ndarray:
            pos = np.minimum(np.searchsorted(gone, ids), gone.size - 1)
            return np.where(gone[pos] == ids, into[pos], ids)

        self.prov_obj = remap(self.prov_obj)
        self._new_prov = [(remap(o), s) for o, s in self._new_prov]
        keep = np.ones(len(objs), dtype=bool)
        keep[free[hit]] = False
        self.objects = objs.take(keep)

    def _merge_provenance(self, now: float) -> None:
        """Keep, per (object, source), the last report time; drop dead objects and old ones."""
        fresh = [(o, s) for o, s in self._new_prov if o.size]
        self._new_prov = []
        obj = np.concatenate([self.prov_obj, *[o for o, _ in fresh]])
        src = np.concatenate([self.prov_src, *[s for _, s in fresh]])
        t = np.concatenate([self.prov_t, *[np.full(o.size, now) for o, _ in fresh]])
        alive = np.sort(self.objects.dt_id)
        pos = np.minimum(np.searchsorted(alive, obj), max(alive.size - 1, 0))
        keep = (now - t <= self.ttl_s) & (alive.size > 0) & (alive[pos] == obj if alive.size
                                                              else False)
        obj, src, t = obj[keep], src[keep], t[keep]
        order = np.lexsort((t, src, obj))
        obj, src, t = obj[order], src[order], t[order]
        last = np.r_[(obj[1:] != obj[:-1]) | (src[1:] != src[:-1]), True] if obj.size else \
            np.zeros(0, bool)
        self.prov_obj, self.prov_src, self.prov_t = obj[last], src[last], t[last]

    def _match_own(self, objs: Objects, rep: Reports, rep_xy: np.ndarray,
                   obj_xy: np.ndarray, match: np.ndarray) -> None:
        """A CAV's own pose goes to its object, or adopts the nearest unowned one in the gate."""
        for r in np.flatnonzero(rep.own >= 0).tolist():
            mine = np.flatnonzero(objs.own == rep.own[r])
            if mine.size:
                match[r] = mine[0]
                continue
            free = np.flatnonzero((objs.own < 0) & compatible(objs.label, rep.label[r]))
            if free.size:
                d = np.hypot(*(obj_xy[free] - rep_xy[r]).T)
                best = int(np.argmin(d))
                if d[best] <= self.gate_m:
                    match[r] = free[best]
                    objs.own[free[best]] = rep.own[r]

    def _match_gate(self, objs: Objects, rep: Reports, rep_xy: np.ndarray,
                    obj_xy: np.ndarray, match: np.ndarray) -> None:
        todo = np.flatnonzero(match < 0)
        if not len(objs) or not todo.size:
            return
        k = min(4, len(objs))
        tree = cKDTree(obj_xy, balanced_tree=False, compact_nodes=False)  # quick to build
        d, j = tree.query(rep_xy[todo], k=k, distance_upper_bound=self.gate_m)
        d, j = d.reshape(todo.size, k), j.reshape(todo.size, k)
        ok = np.isfinite(d)
        jj = np.where(ok, j, 0)
        # a CAV does not report its own body; class groups must agree
        ok &= compatible(objs.label[jj], rep.label[todo][:, None])
        ok &= objs.own[jj] != rep.src[todo][:, None]
        d = np.where(ok, d, np.inf)
        col = np.argmin(d, axis=1)
        rows = np.arange(todo.size)
        hit = np.isfinite(d[rows, col])
        cand_r, cand_o, cand_d = todo[hit], jj[rows, col][hit], d[rows, col][hit]
        # one report per (object, source, list): the nearest. Two lists of one source in a
        # step are the same track at two times and both update the object; two reports in one
        # list are two things that source saw, and only the nearer may take the object.
        when = np.unique(rep.t[cand_r], return_inverse=True)[1].reshape(-1)
        order = np.lexsort((cand_d, when, rep.src[cand_r], cand_o))
        cand_r, cand_o, when = cand_r[order], cand_o[order], when[order]
        key = ((cand_o * (int(rep.src.max()) + 1) + rep.src[cand_r]) * (int(when.max(initial=0))
                                                                       + 1) + when)
        first = np.r_[True, key[1:] != key[:-1]] if key.size else np.zeros(0, dtype=bool)
        match[cand_r[first]] = cand_o[first]

    def _update(self, objs: Objects, rep: Reports, rep_xy: np.ndarray, match: np.ndarray,
                now: float) -> Objects:
        hit = np.flatnonzero(match >= 0)
        if not hit.size:
            return objs
        o = match[hit]
        vals = rep.values[hit].copy()
        vals[:, :2] = rep_xy[hit]
        # the own pose counts 1000 times: it is the CAV's localization, not a detection
        w = np.where(rep.own[hit] >= 0, 1000.0, 1.0)
        n = len(objs)
        wsum = np.bincount(o, weights=w, minlength=n)
        upd = wsum > 0
        for c in (0, 1, 3, 4, 5, 6):
            total = np.bincount(o, weights=w * vals[:, c], minlength=n)
            objs.values[upd, c] = total[upd] / wsum[upd]
        objs.values[o, 2] = vals[:, 2]  # yaw: the last report's (not averaged across ±pi)
        unknown = objs.label[o] == Label.UNKNOWN
        objs.label[o[unknown]] = rep.label[hit][unknown]
        objs.last_seen[upd] = now
        self._new_prov.append((objs.dt_id[o], rep.src[hit]))
        return objs

    def _new_objects(self, objs: Objects, rep: Reports, rep_xy: np.ndarray,
                     match: np.ndarray, now: float) -> Objects:
        left = np.flatnonzero(match < 0)
        if not left.size:
            return objs
        tree = cKDTree(rep_xy[left], balanced_tree=False, compact_nodes=False)
        pairs = tree.query_pairs(self.gate_m, output_type="ndarray")
        if len(pairs):
            a, b = pairs[:, 0], pairs[:, 1]
            ok = (rep.src[left[a]] != rep.src[left[b]]) & compatible(rep.label[left[a]],
                                                                    rep.label[left[b]])
            ok &= (rep.own[left[a]] < 0) | (rep.own[left[b]] < 0)
            pairs = pairs[ok]
        graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])),
                           shape=(left.size, left.size))
        n_new, comp = connected_components(graph, directed=False)
        counts = np.bincount(comp, minlength=n_new)
        vals = np.column_stack([np.bincount(comp, rep_xy[left, 0], n_new),
                                np.bincount(comp, rep_xy[left, 1], n_new)]) / counts[:, None]
        firsts = np.unique(comp, return_index=True)[1]
        rest = rep.values[left[firsts], 2:]
        ids = np.array([next(self._ids) for _ in range(n_new)], dtype=np.int64)
        own = np.full(n_new, -1, dtype=np.int64)
        own_rows = np.flatnonzero(rep.own[left] >= 0)
        own[comp[own_rows]] = rep.own[left[own_rows]]
        label = np.zeros(n_new, dtype=np.int64)
        np.maximum.at(label, comp, rep.label[left])  # a known label beats UNKNOWN (0)
        self._new_prov.append((ids[comp], rep.src[left]))
        new = Objects(ids, np.column_stack([vals, rest]), label, own,
                      np.full(n_new, now), np.full(n_new, now))
        return Objects(*(np.concatenate([getattr(objs, f), getattr(new, f)]) for f in
                         ("dt_id", "values", "label", "own", "first_seen", "last_seen")))

    def sources_of(self) -> dict[int, list[int]]:
        """Object id -> source indices that reported it within object_ttl_s."""
        out: dict[int, list[int]] = {}
        for obj_i, s in zip(self.prov_obj.tolist(), self.prov_src.tolist(), strict=True):
            out.setdefault(obj_i, []).append(s)
        return out

    def sources_for(self, dt_ids: np.ndarray) -> np.ndarray:
        """Distinct source indices that reported any of these objects."""
        return np.unique(self.prov_src[np.isin(self.prov_obj, dt_ids)])
