"""The Config: each setting (settings.py) and its parsing (parse.py), the Config as a whole (config.py), the
handout's tasks (presets.py) and where knots start (topology.py). Imports sim/methods.py only."""
