"""The Model: its fields, pins and the one acceleration (model.py), the spring's terms (forces.py) and the knot
terms with all their parts (terms.py). Imports sim/setup/, sim/runtime.py and sim/frontend.py."""
