"""Theory and the meter: the linear theory, substeps=auto and the one search for a largest stable step
(stability.py), the meter at the state (meter.py). Imports sim/twins/, sim/physics/, sim/setup/ and sim's top."""
