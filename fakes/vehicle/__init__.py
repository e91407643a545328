"""A fake vehicle: the ECU on a python-can bus, and motion along the loaded path."""
