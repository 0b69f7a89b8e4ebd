"""hoverlta.cli."""
