"""The planning parts: path sources (lane, hybrid A*, the hybrid planner), cost maps, prediction, risk, rulebook."""
