"""A student's file live: the file in the window and render (student.py), its sandboxed children (child.py, started
by launcher.py), the scene it drives (scene.py), the checker in the background (verdict.py). Imports app/args.py,
app/files/, sim/ and exercises/."""
