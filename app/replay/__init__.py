"""The replay page: a run packed for the browser (pack.py), the one replayer script that it and the class report
draw with (script.py), the page (page.py) and `biyon replay FILE.npz` (command.py).
Imports sim/setup/ and app/files/."""
