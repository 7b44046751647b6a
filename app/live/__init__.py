"""A student's file live: the file in the window and render (student.py), its sandboxed child (child.py), the scene
its frames drive (scene.py), the checker in the background (verdict.py). Imports app's top, sim/ and exercises/."""
