"""RQ worker of the damper service: `python -m worker`."""
