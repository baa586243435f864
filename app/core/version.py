"""Version of the physics model recorded with every result (bump when results would change).

thesis-2008.2: a quasi-static solve sums its energy, mean power and mean iterations over fixed
time blocks in time order, so a result no longer depends on the solver's thread count or on the
batch it was solved in; the last bits of those summaries differ from thesis-2008.1's."""

MODEL_VERSION = "thesis-2008.2"
