"""The bench: `biyon bench` (command.py), the child that times one implementation (worker.py), its chart
(plot.py). Imports app/args.py, app/files/, app/chart.py and sim/."""
