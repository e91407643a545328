"""The planner's graph: links are vertices, the network's connections are edges (the line graph).

Routing on links, not nodes, keeps SUMO's turn restrictions: a route is a sequence of links
joined by connections. The weight of connection i -> j is the time to cross the junction on the
connection's internal lanes plus the journey time of link j, so a path's weight is the time from
the end of its first link to the end of its last one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike
from scipy.sparse import csr_matrix

from smdt.roadnet.net import RoadNet


@dataclass(frozen=True, eq=False)
class LinkGraph:
    """Connections as CSR in both directions; `conn_*` sorted by (from, to)."""

    n_links: int
    n_nodes: int
    link_from: np.ndarray  # (n_links,) node index of each link's start
    link_to: np.ndarray  # (n_links,) node index of each link's end
    conn_from: np.ndarray  # (n_conns,) link
    conn_to: np.ndarray  # (n_conns,) link
    conn_time: np.ndarray  # (n_conns,) s across the junction
    fwd_ptr: np.ndarray  # (n_links + 1,) CSR over conn order
    rev_order: np.ndarray  # (n_conns,) conn indices sorted by (to, from)
    rev_ptr: np.ndarray  # (n_links + 1,)
    # the CSR index arrays as scipy's csgraph takes them (int32), so no call copies them
    csr_fwd: tuple[np.ndarray, np.ndarray] = field(default=(np.zeros(0, np.int32),) * 2,
                                                   repr=False)
    csr_rev: tuple[np.ndarray, np.ndarray] = field(default=(np.zeros(0, np.int32),) * 2,
                                                   repr=False)

    @staticmethod
    def build(n_links: int, n_nodes: int, links: tuple[ArrayLike, ArrayLike],
              conns: tuple[ArrayLike, ArrayLike, ArrayLike]) -> LinkGraph:
        """`links` = (from node, to node) per link; `conns` = (from link, to link, time)."""
        link_from, link_to = links
        conn_from, conn_to, conn_time = conns
        cf, ct = np.asarray(conn_from, np.int64), np.asarray(conn_to, np.int64)
        order = np.lexsort((ct, cf))
        cf, ct, tm = cf[order], ct[order], np.asarray(conn_time, np.float64)[order]
        keep = np.r_[True, (cf[1:] != cf[:-1]) | (ct[1:] != ct[:-1])]  # one edge per pair
        cf, ct, tm = cf[keep], ct[keep], tm[keep]
        rev = np.lexsort((cf, ct))
        fwd_ptr = np.searchsorted(cf, np.arange(n_links + 1))
        rev_ptr = np.searchsorted(ct[rev], np.arange(n_links + 1))
        i32 = np.int32 if max(n_links, cf.size) < 2**31 else np.int64
        return LinkGraph(
            n_links=n_links,
            n_nodes=n_nodes,
            link_from=np.asarray(link_from, np.int64),
            link_to=np.asarray(link_to, np.int64),
            conn_from=cf, conn_to=ct, conn_time=tm,
            fwd_ptr=fwd_ptr,
            rev_order=rev,
            rev_ptr=rev_ptr,
            csr_fwd=(ct.astype(i32), fwd_ptr.astype(i32)),
            csr_rev=(cf[rev].astype(i32), rev_ptr.astype(i32)),
        )

    @staticmethod
    def from_roadnet(net: RoadNet) -> LinkGraph:
        return LinkGraph.build(net.n_links, net.n_nodes, (net.link_from, net.link_to),
                               (net.conn_from, net.conn_to, net.conn_via_time))

    @property
    def n_conns(self) -> int:
        return self.conn_from.size

    def weights(self, t_link: np.ndarray) -> np.ndarray:
        """(n_conns,) weight of each connection for link journey times `t_link`."""
        return self.conn_time + np.asarray(t_link, dtype=np.float64)[self.conn_to]

    def forward(self, weights: np.ndarray) -> csr_matrix:
        """The graph with these connection weights (non-finite weights are no edge)."""
        if np.isfinite(weights).all():  # the usual case: the CSR structure is the conn order
            return csr_matrix((weights, *self.csr_fwd), shape=(self.n_links,) * 2)
        ok = np.isfinite(weights)
        ptr = np.concatenate(([0], np.cumsum(np.bincount(self.conn_from[ok],
                                                         minlength=self.n_links))))
        return csr_matrix((weights[ok], self.conn_to[ok], ptr), shape=(self.n_links,) * 2)

    def reverse(self, weights: np.ndarray) -> csr_matrix:
        """The reversed graph (edges point from a connection's target to its source)."""
        w = weights[self.rev_order]
        frm = self.conn_from[self.rev_order]
        if np.isfinite(w).all():
            return csr_matrix((w, *self.csr_rev), shape=(self.n_links,) * 2)
        ok = np.isfinite(w)
        to = self.conn_to[self.rev_order]
        ptr = np.concatenate(([0], np.cumsum(np.bincount(to[ok], minlength=self.n_links))))
        return csr_matrix((w[ok], frm[ok], ptr), shape=(self.n_links,) * 2)

    def conn_index(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Connection index of each (a, b) link pair; -1 where not connected."""
        a, b = np.asarray(a, np.int64), np.asarray(b, np.int64)
        keys = self.conn_from * self.n_links + self.conn_to
        want = a * self.n_links + b
        if keys.size == 0:
            return np.full(want.shape, -1)
        pos = np.minimum(np.searchsorted(keys, want), keys.size - 1)
        return np.where(keys[pos] == want, pos, -1)

    def path_cost(self, links: np.ndarray, t_link: np.ndarray) -> float:
        """Weight of a link sequence (end of the first link to end of the last); inf if broken."""
        links = np.asarray(links, np.int64)
        if links.size < 2:
            return 0.0
        conn = self.conn_index(links[:-1], links[1:])
        if np.any(conn < 0):
            return float("inf")
        return float(np.sum(self.conn_time[conn] + np.asarray(t_link)[links[1:]]))

    def blocked_links(self, event_nodes: np.ndarray, event_links: np.ndarray) -> np.ndarray:
        """(n_links,) bool: links with an event, and every link INTO a node with an event.

        The paper's text (Section II-B3) sets "the journey time for links pointing towards these
        intersections" to infinity; Algorithm 1's double loop over N_eve would only block links
        between two event nodes, which lets routes drive into a crowded junction from any other
        node. We follow the text: a node event blocks all of the node's incoming links.
        """
        blocked = np.zeros(self.n_links, dtype=bool)
        blocked[np.asarray(event_links, np.int64)] = True
        node_hit = np.zeros(self.n_nodes, dtype=bool)
        node_hit[np.asarray(event_nodes, np.int64)] = True
        blocked |= node_hit[self.link_to]
        return blocked
