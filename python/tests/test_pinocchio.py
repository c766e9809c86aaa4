"""δ̂_i = M_ii(q): with the URDF inertials as the objects (ρ = mass density), a unit
calibration error on every joint and φ = q̃² (eq. 2), the multi-object measure is the
joint-space inertia matrix's diagonal. Oracle: Pinocchio's crba from the `pin` wheel, on
the vendored Panda with the finger joints locked at 0 (the 7-joint chain to panda_hand)."""

import numpy as np
import pinocchio as pin  # the `pin` wheel: .ci/run installs it, so a missing one is a failure
import pytest

from conftest import PANDA, PANDA_Q


@pytest.fixture(scope="module")
def model():
    full = pin.buildModelFromUrdf(str(PANDA))
    q0 = pin.neutral(full)
    locked = [j for j in range(1, full.njoints) if full.names[j].startswith("panda_finger_joint")]
    for j in locked:
        i = full.joints[j].idx_q
        q0[i] = min(max(0.0, full.lowerPositionLimit[i]), full.upperPositionLimit[i])
    reduced = pin.buildReducedModel(full, locked, q0)
    assert reduced.nq == 7
    return reduced


def test_delta_hat_is_the_crba_diagonal(panda, model):
    data = model.createData()
    rng = np.random.default_rng(20261217)
    qs = [np.array(PANDA_Q)] + [rng.uniform(model.lowerPositionLimit, model.upperPositionLimit) for _ in range(20)]
    for q in qs:
        M = pin.crba(model, data, q)
        diag = np.diag(np.triu(M) + np.triu(M, 1).T)
        path, _ = panda.measure(q, failure="calibration:1", phi="path-length", weighting="inertial")
        euclid, _ = panda.measure(q, failure="calibration:1", phi="euclidean", weighting="inertial")
        np.testing.assert_allclose(path, diag, rtol=1e-12)
        np.testing.assert_allclose(euclid, 2 * (1 - np.cos(1.0)) * diag, rtol=1e-12)


def test_frames_match_pinocchio(panda, model):
    data = model.createData()
    q = np.array(PANDA_Q)
    pin.framesForwardKinematics(model, data, q)
    hand = model.getFrameId("panda_hand")
    np.testing.assert_allclose(panda.frames(q).tool_pose, data.oMf[hand].homogeneous, atol=1e-12)
