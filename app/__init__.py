"""biyon's application side: the command line, drawing, windows, charts and benchmarks (no physics here)."""
