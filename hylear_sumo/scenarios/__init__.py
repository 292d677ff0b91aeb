"""The scenario catalogue, scenes and splits, and the actors' scripts."""
