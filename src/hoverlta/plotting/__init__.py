"""hoverlta.plotting."""
