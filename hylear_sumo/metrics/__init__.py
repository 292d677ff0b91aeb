"""Episode metrics and Table 1."""
