"""Compiled scenes kept by structure, shared by the window and the chart studies: a config whose structure
(Config.structure(): what the kernels depend on) was built before gets that scene back, retuned, with no recompile.
Beyond `keep` scenes, the least recently used one that is not in use is freed (its fields; Taichi keeps kernels)."""


class Scenes:
    def __init__(self, keep=None):
        self.keep = keep  # None: keep every scene (a study's few dozen)
        self._kept = {}  # structure -> scene, most recently used last

    def get(self, cfg, busy=()):
        """A scene for cfg, retuned to it. `busy`: scenes in use now, which must not be handed out twice (the duel
        of two methods of one structure gets a second scene, not kept)."""
        key = cfg.structure()
        sc = self._kept.get(key)
        if sc is None or any(sc is b for b in busy):
            from .scene import Scene  # Taichi on first use: the CLI's parser imports this module without it

            sc = Scene(cfg)
            if key not in self._kept:
                self._kept[key] = sc
        if key in self._kept:
            self._kept[key] = self._kept.pop(key)  # most recently used last
        self._evict(busy)
        sc.retune(cfg)
        return sc

    def _evict(self, busy):
        while self.keep is not None and len(self._kept) > self.keep:
            key = next((k for k, sc in self._kept.items() if all(sc is not b for b in busy)), None)
            if key is None:
                return
            self._kept.pop(key).destroy()

    def clear(self):
        """Free every kept scene."""
        for sc in self._kept.values():
            sc.destroy()
        self._kept.clear()
