"""Measured dyno files in, SI arrays out (one module per format), and their characterisation.

Depends on app.physics only (never on the web, SQL or queue layers)."""
