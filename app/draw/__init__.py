"""Drawing, shared by the window and render: GGUI's vertex fields and the window's opening (drawing.py), the
camera and framing (view.py). Imports app/files/ and sim/."""
