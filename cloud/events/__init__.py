"""Traffic events: the event book (open/clear with hysteresis) and the hold while unobserved."""
