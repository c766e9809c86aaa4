#!/usr/bin/env python3
"""Pinocchio's joint-space inertia matrix M(q) (crba) of the vendored Panda, for the check
that faultline's all-joint delta-hat equals diag(M) at rho = mass density.

Writes benches/peers/reference/panda_crba_diag.json (committed: the Rust test
benches/peers/tests/crba_diag.rs reads it without Python). benches/peers/run.sh runs it;
by hand, from the repository root, with `pin` installed:

    python benches/peers/pinocchio/crba_diag.py

The model is the one of fixtures/reference/pinocchio_reference.py and of bench.cpp: the
full URDF, the finger joints locked at 0 (clamped into their limits) and merged by
pin.buildReducedModel -> the 7-joint chain panda_link0 -> panda_hand.
"""

import json
import os
import sys

import numpy as np
import pinocchio as pin

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))
URDF_REL = "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf"
OUT_REL = "benches/peers/reference/panda_crba_diag.json"
HOME = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
SEED = 20261215
N_RANDOM = 30


def main():
    full = pin.buildModelFromUrdf(os.path.join(REPO, URDF_REL))
    q_full = pin.neutral(full)
    locked = []
    for j in range(1, full.njoints):
        if full.names[j].startswith("panda_finger_joint"):
            locked.append(j)
            iq = full.joints[j].idx_q
            q_full[iq] = min(max(0.0, full.lowerPositionLimit[iq]), full.upperPositionLimit[iq])
    model = pin.buildReducedModel(full, locked, q_full)
    data = model.createData()
    assert model.nq == 7 and model.nv == 7
    assert np.allclose(model.armature, 0.0)

    rng = np.random.default_rng(SEED)
    qs = [np.array(HOME)] + [rng.uniform(model.lowerPositionLimit, model.upperPositionLimit) for _ in range(N_RANDOM)]
    configs = []
    for q in qs:
        M = np.array(pin.crba(model, data, q))
        M = np.triu(M) + np.triu(M, 1).T
        # M e_i = rnea(q, 0, e_i) - g: the diagonal from a second algorithm.
        g = pin.computeGeneralizedGravity(model, data, q)
        for i in range(7):
            e = np.zeros(7)
            e[i] = 1.0
            assert abs(pin.rnea(model, data, q, np.zeros(7), e)[i] - g[i] - M[i, i]) < 1e-12
        configs.append(dict(q=[float(v) for v in q], crba_diagonal=[float(M[i, i]) for i in range(7)],
                            mass_matrix=[[float(v) for v in r] for r in M]))

    out = dict(
        generator="benches/peers/pinocchio/crba_diag.py",
        pinocchio_version=pin.__version__,
        numpy_version=np.__version__,
        urdf=URDF_REL,
        base="panda_link0",
        tip="panda_hand",
        joint_names=[model.names[i] for i in range(1, model.njoints)],
        notes=(
            "crba_diagonal[i-1] = M_ii(q) of pin.crba (kg m^2), the composite inertia of links i..7 (fingers locked at 0 "
            "and merged into link 7 with the hand) about joint i's axis; checked against RNEA. faultline's all-joint "
            "delta-hat with the URDF inertials as the objects (rho = mass density), calibration error 1 on every joint and "
            "the path-length phi (q~^2) equals it; with the Euclidean phi 2(1 - cos q~) it is 2(1 - cos 1) times it. "
            "Configurations: [0] = home %s, then %d samples numpy.random.default_rng(%d).uniform(lower, upper)."
            % (HOME, N_RANDOM, SEED)
        ),
        configurations=configs,
    )
    with open(os.path.join(REPO, OUT_REL), "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote %s: %d configurations" % (OUT_REL, len(configs)))


if __name__ == "__main__":
    sys.exit(main())
