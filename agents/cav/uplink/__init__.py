"""The CAV's uplink: live messages on the active link, the rest queued on disk."""
