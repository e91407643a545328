"""The planner of Algorithm 1: fastest routes for many users on the link graph."""
