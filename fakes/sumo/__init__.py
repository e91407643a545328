"""The one libsumo world the fakes drive: vehicles on routes, events as plain data."""
