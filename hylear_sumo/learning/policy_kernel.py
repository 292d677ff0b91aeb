"""NavSAC's policy π(·|s) for one observation, compiled with numba, for the collectors that draw their
actions from it (HyLEAR's interposed collector, NavSAC-p's collectors; issue 20 item 2).

Why not torch: a collector runs the policy on one observation between the simulation, the hybrid planner
and IS-DESPOT, so the network's weights and torch's code are out of the caches at each call. There
torch's forward pass of the shipped 48 × 48 RGB policy costs 0.7-1.0 ms of CPU (1.5-1.8 ms inside a
collector episode), this one 0.26-0.28 ms (``scripts/pi_cost.py``; docs/benchmarks.md, "Issue 20 item 2,
session 13"). It is the same network — the trunk's valid convolutions with ReLU, its dense layer, the
policy head — in float32, with its sums in another order than torch's: the logits agree with torch's to
float32 rounding (tests/test_policy_kernel.py), so a draw from π differs only where the uniform falls within that
rounding of a boundary of π's cumulative sum. The agents that act greedily at test time (``navsac-p``,
``hylear``) keep torch's forward pass, so the committed results stay reproducible to the bit.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hylear_sumo import jit_cache

jit_cache.ensure_fresh()

_JIT = {"cache": True, "nogil": True, "boundscheck": False}


@njit(**_JIT)
def scaled(image):
    """The uint8 image (H, W, C) as float32 in [0, 1] (the trunk's ``float().div_(255.0)``)."""
    h, w, c = image.shape
    out = np.empty((h, w, c), np.float32)
    for i in range(h):
        for j in range(w):
            for k in range(c):
                out[i, j, k] = np.float32(image[i, j, k]) / np.float32(255.0)
    return out


@njit(**_JIT)
def conv_relu(x, weight, bias, stride):
    """A valid convolution and ReLU: ``x`` (H, W, C), ``weight`` (KH, KW, C, OC), ``bias`` (OC,) ->
    (OH, OW, OC). The output channels are the innermost loop, contiguous in ``weight``: the loop LLVM
    vectorises."""
    h, w, c_in = x.shape
    kh, kw, _, c_out = weight.shape
    oh, ow = (h - kh) // stride + 1, (w - kw) // stride + 1
    out = np.empty((oh, ow, c_out), np.float32)
    acc = np.empty(c_out, np.float32)
    for oy in range(oh):
        for ox in range(ow):
            for o in range(c_out):
                acc[o] = bias[o]
            for ky in range(kh):
                for kx in range(kw):
                    for c in range(c_in):
                        v = x[oy * stride + ky, ox * stride + kx, c]
                        for o in range(c_out):
                            acc[o] += v * weight[ky, kx, c, o]
            for o in range(c_out):
                out[oy, ox, o] = acc[o] if acc[o] > 0.0 else np.float32(0.0)
    return out


@njit(**_JIT)
def dense(x, weight, bias, relu):
    """``x`` (I,) times ``weight`` (I, O) plus ``bias`` (O,), with ReLU where ``relu``."""
    n_in, n_out = weight.shape
    acc = bias.copy()
    for i in range(n_in):
        v = x[i]
        for o in range(n_out):
            acc[o] += v * weight[i, o]
    if relu:
        for o in range(n_out):
            if acc[o] < 0.0:
                acc[o] = np.float32(0.0)
    return acc


def _f32(t) -> np.ndarray:
    """A copy (torch's ``numpy()`` shares the tensor's memory, which ``load_state_dict`` writes in place)."""
    return np.array(t.detach().cpu().numpy(), dtype=np.float32, order="C", copy=True)


class CompiledPolicy:
    """π(·|s) of a :class:`~hylear_sumo.learning.navsac.NavSACPolicy`, from a copy of its weights laid out
    for the loops above; :meth:`load` again after the network's weights change."""

    def __init__(self, net) -> None:
        self.load(net)

    def load(self, net) -> None:
        from torch import nn

        convs = [m for m in net.trunk.conv if isinstance(m, nn.Conv2d)]
        for m in convs:
            if m.padding != (0, 0) or m.dilation != (1, 1) or m.groups != 1 or m.stride[0] != m.stride[1]:
                raise ValueError(f"CompiledPolicy: a convolution it does not compute: {m}")
        self.convs = [(_f32(m.weight).transpose(2, 3, 1, 0).copy(), _f32(m.bias), int(m.stride[0])) for m in convs]
        first = net.trunk.dense[0]
        w = _f32(first.weight)  # (features, conv outputs + vector)
        h, wd, _ = net.trunk.image_shape
        for m in convs:  # valid convolutions: the last one's output is (C, H, W)
            h, wd = (h - m.kernel_size[0]) // m.stride[0] + 1, (wd - m.kernel_size[1]) // m.stride[1] + 1
        c = convs[-1].out_channels
        n_conv = c * h * wd
        # torch flattens the last convolution's output as (C, H, W), the loops leave it (H, W, C)
        order = np.arange(n_conv).reshape(c, h, wd).transpose(1, 2, 0).ravel()
        w = np.concatenate([w[:, :n_conv][:, order], w[:, n_conv:]], axis=1)
        self.image_shape = tuple(net.trunk.image_shape)
        self.vector_size = w.shape[1] - n_conv
        self.layers = [(np.ascontiguousarray(w.T), _f32(first.bias), True)]
        head = [m for m in net.policy.net if isinstance(m, nn.Linear)]
        for k, m in enumerate(head):
            self.layers.append((np.ascontiguousarray(_f32(m.weight).T), _f32(m.bias), k < len(head) - 1))

    def logits(self, image: np.ndarray, vector: np.ndarray) -> np.ndarray:
        """The policy head's logits (float32) for one observation: ``image`` (H, W, C) uint8, ``vector``."""
        vector = np.asarray(vector, dtype=np.float32).ravel()
        if image.shape != self.image_shape or vector.size != self.vector_size:  # the loops do not check bounds
            raise ValueError(f"CompiledPolicy: an image {image.shape} and vector {vector.shape} of other sizes")
        x = scaled(np.ascontiguousarray(image))
        for weight, bias, stride in self.convs:
            x = conv_relu(x, weight, bias, stride)
        z = np.concatenate([x.ravel(), vector])
        for weight, bias, relu in self.layers:
            z = dense(z, weight, bias, relu)
        return z

    def probabilities(self, image: np.ndarray, vector: np.ndarray) -> np.ndarray:
        """π(·|s) in float64 (a softmax of the logits), summing to 1."""
        z = self.logits(image, vector).astype(np.float64)
        e = np.exp(z - z.max())
        return e / e.sum()
