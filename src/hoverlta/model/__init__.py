"""hoverlta.model."""
