"""The only code that speaks SQL: models, sessions, migrations and the repository functions."""
