"""Kinds and helpers both games use: the level camera, steering along spline paths."""
