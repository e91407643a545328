"""The field proof-of-concept demo (paper Section IV) on real daemons over loopback."""
