"""Drawing, shared by the window and render: the scene into GGUI's vertex fields (drawing.py), the window's
opening and its frame read back (gui.py), the camera and framing (view.py). Imports app/files/ and sim/."""
