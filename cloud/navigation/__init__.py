"""The navigation service: users, their routes and versions, event-triggered re-plans.

navigator holds the service (initial routes, re-plans, refused reroutes), route_store the users
and their route versions; routes come from `smdt.cloud.routing.plan_routes`.
"""
