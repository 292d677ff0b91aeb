"""What the results say: Table 1 from a store or results files, the claims, the paper's table beside
ours, and the figures."""
