# %% [markdown]
# # How far does a Panda move if a joint fails — and where should it stand?
#
# A notebook-style tour (cells marked `# %%`; open it in Jupyter with jupytext, or run it
# as a script). It loads the vendored Franka Panda URDF, measures the expected motion of
# every link under a free-swinging failure of each joint (δ̂_i, eq. 26, in m² for unit
# density), checks the gradient, and uses the arm's one spare degree of freedom to find the
# configuration of the same hand pose that is most tolerant of such a failure.

# %%
import pathlib

import numpy as np

import faultline

REPO = pathlib.Path(__file__).resolve().parents[2]
PANDA = REPO / "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf"
robot = faultline.Robot.load(PANDA, tip="panda_hand")
print(robot)
q = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])

# %% [markdown]
# ## The measures at q
# `values[i]` is δ̂ for a failure of joint i+1; `gradient[i]` its derivative in q.

# %%
values, gradient = robot.measure(q, failure="free-swinging")
for i, (v, s) in enumerate(zip(values, robot.joint_errors(q, "free-swinging")[2]), start=1):
    print(f"joint {i}: δ̂ = {v:.4e} m²  ({s})")
print("total Σ δ̂ =", values.sum())

# %% [markdown]
# The analytic gradient agrees with a central difference (a quick check anyone can run) —
# except for the joints whose axis is vertical at q (1 and 7 here): gravity has no torque
# on them, so q̃ = 0, but tilt the axis by any amount and the joint swings all the way to
# its lowest point. δ̂ jumps there; the gradient is that of the neutral side (zero).

# %%
h = 1e-6
e = np.zeros(7)
e[1] = h
fd = (robot.measure(q + e, failure="free-swinging")[0] - robot.measure(q - e, failure="free-swinging")[0]) / (2 * h)
status = robot.joint_errors(q, "free-swinging")[2]
smooth = np.array([not s.startswith("neutral") for s in status])
print("max |∂δ̂/∂q_2 − central difference| over the non-neutral joints =", np.abs(gradient[smooth, 1] - fd[smooth]).max())
print("central difference of δ̂_7 (the jump, O(1/h)) =", fd[6])
assert np.abs(gradient[smooth, 1] - fd[smooth]).max() < 1e-6 * np.abs(gradient).max()

# %% [markdown]
# ## Where joint 2 comes to rest if it loses its brake

# %%
s = robot.settle(q, 2)
print(s, "settled at", np.round(s.settled_q, 3))

# %% [markdown]
# ## The most and least tolerant configuration of this hand pose
# Gradient projection (eq. 35) finds a local best from q; the self-motion loops give the
# global best and worst over every configuration that keeps the hand where it is.

# %%
best = robot.optimize(q, failure="free-swinging", direction="best")
print(best)
loops = robot.self_motion(q, failure="free-swinging", all_loops=True)
print(loops)
print(f"the worst configuration moves the links {loops.worst.cost / loops.best.cost:.2f}× as much as the best")
tool = robot.frames(q).tool_pose
assert np.allclose(robot.frames(loops.best.q).tool_pose, tool, atol=1e-8)
assert loops.best.cost <= best.cost + 1e-12
