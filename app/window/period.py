"""The period the panel shows: measured from the main scene's motion each frame of it (sim/theory/period.py), afresh
when the scene changes or resets; for the one spring of task 3, beside 2π·√(m/k) at the constants it runs. The
motion's signal comes with the sums that the window's health check launches each frame (Scene.parts)."""

from sim.theory import period

MOST_KNOTS = 1000  # larger scenes (the drape) have no one mode to time


class PeriodWatch:
    def __init__(self):
        self.scene, self.cfg, self.frame, self.crossings = None, None, None, period.Crossings()

    def add(self, sc):
        if sc.cfg.motion != "physics" or sc.n > MOST_KNOTS:
            self.scene = None
            return
        if sc is not self.scene or sc.frame < (self.frame or 0) or sc.cfg is not self.cfg:
            self.scene, self.cfg, self.crossings = sc, sc.cfg, period.Crossings()
        elif sc.frame == self.frame:
            return
        self.frame = sc.frame
        self.crossings.add(sc.time, sc.parts().signal)

    def line(self, sc):
        """The panel's line, or None where no period is timed."""
        if self.scene is not sc:
            return None
        measured = self.crossings.period
        got = f"{measured:.4g} s" if measured else "-"
        if period.one_spring(sc.cfg):
            return f"period {got}, 2pi sqrt(m/k) {period.spring_period(sc.cfg.k, sc.cfg.m):.4g} s"
        return f"lowest mode's period {got}"
