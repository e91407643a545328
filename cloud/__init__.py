"""Cloud DT engine: ingest, fusion, traffic state, events, planner (Algorithm 1) and HTTP API."""
