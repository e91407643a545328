"""The navigation service: users, their routes and versions, event-triggered re-plans."""
