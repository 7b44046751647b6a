"""The facade that app/, studies/ and exercises/ drive: the Scene (scene.py), its sums (sums.py), the cache of
compiled scenes (scenes.py) and the loop (run.py). Imports every room of sim/ but the twins."""
