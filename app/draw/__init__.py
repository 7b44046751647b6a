"""Drawing, shared by the window and render: the scene into GGUI's vertex fields (drawing.py), the window's
opening and its frame read back (gui.py), the camera and framing (view.py), the energy chart and the arrows on the
canvas (chart.py, arrows.py), their colours (colours.py), and lines of Japanese text as canvas triangles (text.py,
with Pillow; no Taichi). Imports app/files/ and sim/."""
