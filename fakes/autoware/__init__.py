"""Fake Autoware: Autoware.AI's waypoint_loader and Universe's AD API routing."""
