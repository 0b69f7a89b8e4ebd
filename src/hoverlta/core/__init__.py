"""hoverlta.core."""
