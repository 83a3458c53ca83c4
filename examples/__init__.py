"""Example trip specs for the bundled demo database (installed with tripsmt)."""
