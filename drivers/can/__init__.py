"""CAN vehicle interface: python-can bus with a cantools DBC."""
