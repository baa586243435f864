"""Damper modeling service: physics core (`app.physics`) and, later, the team service around it."""
