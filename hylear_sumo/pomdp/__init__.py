"""The POMDP speed planner (methods.md section 2): model, particle belief, IS-DESPOT search."""
