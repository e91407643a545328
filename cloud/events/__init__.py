"""Traffic events: the event book (open/clear with hysteresis), the hold while unobserved, and
the field detection rules (rules: pure; field_rules, link_tracks: their memory)."""
