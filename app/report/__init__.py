"""The class report: the page (page.py), its CSS and script (assets.py), similar pairs (similarity.py) and the
shrunk counterexample as SVG (counterexample.py). Imports exercises/ and app/replay/ (the replayer)."""
