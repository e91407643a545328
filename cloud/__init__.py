"""Cloud DT engine: `monitoring/` -> `events/` -> `navigation/` -> `routing/`, served by `api`."""
