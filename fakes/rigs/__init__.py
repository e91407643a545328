"""Whole rigs on loopback: real daemons with fake radios, Autoware and ECU around them."""
