"""Exact definitions of the non-SI units the edges of the service read and write (dyno logs, setup
sheets). Each edge keeps its own table of the spellings it accepts; the factors come from here, so a
conversion constant exists once."""

INCH_M = 0.0254
"""1 in [m] (exact by definition)."""
LBF_N = 4.4482216152605
"""1 lbf [N] (exact by definition: 0.45359237 kg x 9.80665 m/s^2)."""
KGF_N = 9.80665
"""1 kgf [N] (exact by definition: standard gravity on 1 kg)."""
