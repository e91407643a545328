"""What the routing tests share: random link graphs, and planning one batch with landmarks and
without to check that both give the same routes."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pytest

from smdt.cloud.routing import planner as pl
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.tuning import Tuning


def _random_graph(rng: np.random.Generator, n_nodes: int, n_links: int, keep: float = 0.8
                  ) -> LinkGraph:
    link_from = rng.integers(0, n_nodes, n_links)
    link_to = rng.integers(0, n_nodes, n_links)
    # a connection wherever one link ends at the node the next starts from (some turns banned)
    a, b = np.nonzero(link_to[:, None] == link_from[None, :])
    ok = rng.random(a.size) < keep
    a, b = a[ok], b[ok]
    return LinkGraph.build(n_links, n_nodes, (link_from, link_to),
                           (a, b, rng.uniform(0, 3, a.size)))


@pytest.fixture(scope="session")
def random_graph() -> Callable[..., LinkGraph]:
    """`random_graph(rng, n_nodes, n_links, keep=0.8)`: random links, a share `keep` of turns."""
    return _random_graph


@dataclass(frozen=True)
class Batch:
    """80 random trips on a graph with 5 % of its links blocked, planned both ways."""

    origin: np.ndarray
    dest: np.ndarray
    blocked: np.ndarray
    fast: pl.PlanResult  # with landmarks
    plain: pl.PlanResult  # plain trees


def _plan_both(rng: np.random.Generator, graph: LinkGraph, t: np.ndarray, lm: Landmarks
               ) -> Batch:
    blocked = rng.random(graph.n_links) < 0.05
    origin, dest = rng.integers(0, graph.n_links, 80), rng.integers(0, graph.n_links, 80)
    fast = pl.plan_routes(graph, origin, dest, t, blocked=blocked, landmarks=lm)
    plain = pl.plan_routes(graph, origin, dest, t, blocked=blocked)
    # and goal-directed whatever the planner would pick on its own
    forced = pl.plan_routes(graph, origin, dest, t, blocked=blocked, landmarks=lm,
                            tuning=Tuning(tree_links=0, tree_share=np.inf))
    for res in (fast, forced):
        assert res.status.tolist() == plain.status.tolist()
        assert res.cost == pytest.approx(plain.cost)
    return Batch(origin, dest, blocked, fast, plain)


@pytest.fixture(scope="session")
def plan_both() -> Callable[[np.random.Generator, LinkGraph, np.ndarray, Landmarks], Batch]:
    """`plan_both(rng, graph, t, landmarks)`: a Batch whose two plans agree on every trip."""
    return _plan_both
