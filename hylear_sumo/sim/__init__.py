"""The simulation session on libsumo, the road network, the world state and the safety checks."""
