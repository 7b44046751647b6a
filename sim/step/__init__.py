"""How a scene runs: each method's passes (passes.py) per knot (integrators.py), on the lanes (lanes.py, flow.py),
implicit (implicit.py), and the Plan that picks (plan.py, machine.py). Imports theory/, physics/ and sim's top."""
