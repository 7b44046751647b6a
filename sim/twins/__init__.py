"""The NumPy twins: the answer key's SpringModel and each method's step (reference.py), the bench's vectorised
net (numpy_net.py). Imports sim/physics/terms.py, sim/setup/ and sim/methods.py."""
