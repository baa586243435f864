"""Version of the physics model recorded with every result (bump when results would change)."""

MODEL_VERSION = "thesis-2008.1"
