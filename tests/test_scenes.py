"""sim/facade/scenes.py: the compiled scenes that the window and the studies share, kept by structure."""

import dataclasses

from sim import build
from sim.facade.scenes import Scenes


def test_a_config_of_the_same_structure_gets_its_scene_back_retuned():
    scenes = Scenes()
    cfg = build("6", settings={"precision": "f64", "arch": "cpu"})
    first = scenes.get(cfg)
    stiffer = dataclasses.replace(cfg, k=900.0, dt=1 / 120)  # runtime settings: no new compile
    again = scenes.get(stiffer)
    assert again is first and again.cfg.k == 900.0 and again.dt == 1 / 120 and again.k[None] == 900.0
    other = scenes.get(dataclasses.replace(cfg, integrator="rk4"))  # another method: another structure
    assert other is not first
    duel = scenes.get(cfg, busy=[first])  # in use: a second scene of the same structure, not kept
    assert duel is not first and scenes.get(cfg) is first


def test_beyond_keep_the_least_recently_used_idle_scene_is_freed():
    scenes = Scenes(keep=2)
    cfg = build("6", settings={"precision": "f64", "arch": "cpu"})
    a = scenes.get(cfg)
    b = scenes.get(dataclasses.replace(cfg, integrator="rk4"))
    scenes.get(cfg)  # a is now the most recently used
    c = scenes.get(dataclasses.replace(cfg, integrator="heun"), busy=[b])  # b is busy: a goes, though more recent
    assert a.fields.tree is None and b.fields.tree is not None and c.fields.tree is not None
    scenes.clear()
    assert b.fields.tree is None and c.fields.tree is None
