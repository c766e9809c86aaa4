"""The bindings' gradients against central differences of their own values, over random
configurations (the paper's eqs. 29–34 through the Python layer)."""

import numpy as np
import pytest


def central(f, q, h=1e-6):
    q = np.asarray(q, dtype=float)
    cols = []
    for j in range(len(q)):
        e = np.zeros_like(q)
        e[j] = h
        cols.append((f(q + e) - f(q - e)) / (2 * h))
    return np.stack(cols, axis=-1)


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("failure", ["free-swinging", "calibration:0.2"])
@pytest.mark.parametrize("phi", ["euclidean", "path-length"])
def test_measure_gradient_is_the_derivative(panda, seed, failure, phi):
    rng = np.random.default_rng(seed)
    q = rng.uniform(panda.lower + 0.2, panda.upper - 0.2)
    values, gradient = panda.measure(q, failure=failure, phi=phi)
    fd = central(lambda x: panda.measure(x, failure=failure, phi=phi)[0], q)
    scale = np.abs(gradient).max()
    assert np.abs(gradient - fd).max() < 1e-6 * scale + 1e-12
    assert values.shape == (7,) and gradient.shape == (7, 7)


def test_settle_gradient_is_the_derivative(panda):
    q = np.array([0.3, -0.5, 0.2, -2.0, 0.4, 1.2, 0.1])
    for joint in (2, 4, 6):
        s = panda.settle(q, joint)
        if s.hit_stop or s.neutral:
            continue
        fd = central(lambda x: np.array([panda.settle(x, joint).joint_error]), q)[0]
        assert np.abs(s.gradient - fd).max() < 1e-6


def test_gradient_is_a_view_not_a_copy(panda):
    _, gradient = panda.measure("home", failure="free-swinging")
    # the n×n result is the moved Rust buffer reshaped, not copied
    assert gradient.base is not None and gradient.flags["C_CONTIGUOUS"]
