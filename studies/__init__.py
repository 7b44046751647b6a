"""The studies behind `biyon chart` and the meter's measured figures, on top of the runtime physics (sim/): speed
against accuracy (work_precision), where each method fails (stability_chart), how its energy drifts
(energy_drift), and where a damped scene starts to gain energy (energy_gain). They share sim/facade/scenes.py's cache
and sim/theory/stability.py's one search for the largest stable step. f64 on the CPU."""
