"""The live window: the loop (loop.py), the panel, what keys and sliders do (controls.py), the task and its scenes
(stage.py), the mouse and its grab. Imports app/draw/, app/files/ and sim/."""
