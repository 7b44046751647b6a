"""The sphere contact's Coulomb friction: the drape rests on its sphere with the preset's μ = 0.5 and slides off
without it; the Taichi contact and the NumPy baseline's agree.

The resting and sliding runs use the drape's cloth at 64² (SMALL: the same material, k = Y/h and c scaled with h as
the preset does, so the strain under gravity m·g/(k·h) is the preset's): a quarter of the knots and fewer
substeps, the same outcome. The 128² preset itself is run by tests/test_meter.py and tests/test_render.py."""

import dataclasses

import numpy as np
import pytest
from conftest import scene, tier

from sim import build
from sim.twins.numpy_net import NumpyNet

SMALL = dict(size="64", spacing=1 / 64, k=3e4 * 64, c=1e4 / 64)


def _on_sphere(sc):
    x = sc.state()[0]
    centre, radius = np.array(sc.cfg.sphere[:3]), sc.cfg.sphere[3]
    near = np.abs(np.linalg.norm(x - centre, axis=1) - radius) < 0.05
    return near.mean(), x[:, 1].mean()


@pytest.mark.slow
def test_the_drape_rests_on_its_sphere_with_friction():
    sc = scene("drape", **SMALL)
    assert sc.cfg.friction == 0.5
    sc.advance(600)  # 10 s
    near, centroid = _on_sphere(sc)
    assert near >= 0.5 and centroid > -0.3, (near, centroid)


@pytest.mark.slow
def test_without_friction_the_drape_slides_off():
    sc = scene("drape", friction=0, **SMALL)
    sc.advance(240)  # 4 s
    near, centroid = _on_sphere(sc)
    assert centroid < -0.3 and near < 0.5, (near, centroid)


@pytest.mark.parametrize("mu", tier([0.0, 0.5, 5.0], {0.5}))
def test_taichi_and_numpy_contact_agree(mu):
    settings = dict(size="9,9", spacing=1 / 9, height=0.2, k=3e4 * 9, c=1e4 / 9, friction=mu, substeps=1)
    sc = scene("drape", **settings)
    ref = NumpyNet(build("drape", settings=dict(settings, precision="f64", arch="cpu")), np.float64)
    rng = np.random.default_rng(5)
    x = ref.x.reshape(-1, 3) + rng.normal(0, 0.01, (81, 3))
    v = rng.normal(0, 0.5, (81, 3))
    sc.set_state(x, v)
    ref.x[:], ref.v[:] = x.reshape(ref.x.shape), v.reshape(ref.v.shape)
    h = 1e-3
    sc.retune(dataclasses.replace(sc.cfg, substeps=1, dt=h))
    sc.advance(1)
    ref.step(h)
    xs, vs = sc.state()
    inside = np.linalg.norm(x, axis=1) < 0.3
    assert inside.sum() > 10  # the contact acts on many knots
    np.testing.assert_allclose(xs, ref.x.reshape(-1, 3), atol=1e-12)
    np.testing.assert_allclose(vs, ref.v.reshape(-1, 3), atol=1e-9)
