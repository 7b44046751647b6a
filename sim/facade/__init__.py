"""The facade that app/, studies/ and exercises/ drive: the Scene (scene.py), its state in and out (exchange.py), its
sums (sums.py), the cache of compiled scenes (scenes.py), the loop (run.py). Imports every room of sim/ but twins/."""
