"""Fake radios: fault-injecting proxies per link, and a man in the middle for the cloud API."""
