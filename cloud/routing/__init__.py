"""The planner of Algorithm 1: fastest routes for many users on the link graph.

`plan_routes` (planner) is the one entry; it picks per batch between
  trees    exact shortest-path trees (batched scipy Dijkstra), and loops back to a user's link,
  pruned   goal-directed search on pruned subgraphs, first trying proofs by tight walks from
  descent, all with lower bounds from
  bounds   landmarks (large networks) or the exact free-flow table (small ones).
graph holds the link graph (links as vertices, connections as edges), csr the toolkit for many
routes as one CSR, predict the journey times a route meets when it gets there (queues fading),
assign the spreading of a batch over the network (incremental assignment on the traffic state's
Greenshields law), tuning the `Tuning` of every threshold, cli `smdt route`.
"""

from smdt.cloud.routing.assign import Load
from smdt.cloud.routing.bounds import Landmarks
from smdt.cloud.routing.graph import LinkGraph
from smdt.cloud.routing.planner import DEGRADED, OK, STATUS, UNREACHABLE, PlanResult, plan_routes
from smdt.cloud.routing.tuning import Tuning

__all__ = ["DEGRADED", "OK", "STATUS", "UNREACHABLE", "Landmarks", "LinkGraph", "Load",
           "PlanResult", "Tuning", "plan_routes"]
