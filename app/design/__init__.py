"""Target-curve design: which adjuster settings, or which valving within bounds, give a target
peak-velocity curve. Calls app.physics only (batched solves)."""
