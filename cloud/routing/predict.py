"""Journey times a route will meet: the delay seen on a link now fades toward free flow by the
time a user gets there, so a queue far ahead weighs less than one at the next junction.

The traffic state already fades what it saw on a link that is no longer observed (its density
decays with the evidence's age, monitoring.traffic); here the delay over free flow it reports
fades further with the time a user needs to reach the link, with the queue's time constant
`Tuning.queue_fade_s` (inf: journey times as they are now). The time to reach a link is the
free-flow time from the nearest origin of the batch: the earliest any of its users can be
there, which keeps the most of each queue.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse.csgraph import dijkstra

from smdt.cloud.routing.graph import LinkGraph


def ahead(t_now: np.ndarray, t_free: np.ndarray, reach_s: np.ndarray, fade_s: float
          ) -> np.ndarray:
    """(n_links,) journey time expected at each link `reach_s` from now: free flow plus the
    delay seen now, faded with time constant `fade_s`."""
    delay = np.maximum(np.asarray(t_now, np.float64) - t_free, 0.0)
    if not np.isfinite(fade_s):
        return t_free + delay
    return t_free + delay * np.exp(-np.maximum(reach_s, 0.0) / fade_s)


def reach(graph: LinkGraph, t_free: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """(n_links,) free-flow time from the nearest of `origin` (links, from their ends) to the
    start of each link (one multi-source Dijkstra): 0 at an origin, inf where none leads."""
    origin = np.unique(np.asarray(origin, np.int64))
    dist = dijkstra(graph.forward(graph.weights(t_free)), directed=True, indices=origin,
                    min_only=True)
    out = np.maximum(dist - t_free, 0.0)
    out[origin] = 0.0
    return out
