"""The collectors' compiled π (hylear_sumo/learning/policy_kernel.py) is the network's π: torch's logits to
float32 rounding, for both observations and the shipped weights, and it follows new weights."""

import numpy as np
import pytest
import torch

from hylear_sumo.learning.configs import NavSACConfig
from hylear_sumo.learning.navsac import NavSACPolicy
from hylear_sumo.learning.policy import DEFAULT_CHECKPOINTS, load_policy
from hylear_sumo.learning.policy_kernel import CompiledPolicy
from hylear_sumo.observation.encoder import VECTOR_SIZE

RGB = {"observation": "rgb", "image_height": 48, "image_width": 48, "image_resolution": 0.8, "image_ego_row": 42}


def torch_logits(net, image, vector):
    with torch.inference_mode():
        return net.logits(torch.from_numpy(image)[None], torch.from_numpy(vector)[None])[0].numpy()


def observations(shape, n, seed=0):
    rng = np.random.default_rng(seed)
    for k in range(n):
        image = rng.integers(0, 256, shape, dtype=np.uint8)
        if k % 3 == 1:  # a sparse picture, as the encoder draws them: most cells 0
            image[rng.random(shape[:2]) < 0.9] = 0
        yield image, rng.standard_normal(VECTOR_SIZE).astype(np.float32)


@pytest.mark.parametrize("kw", [RGB, {}], ids=["rgb-48", "layers"])
def test_the_compiled_logits_are_torchs_to_float32_rounding(kw):
    cfg = NavSACConfig(**kw)
    torch.manual_seed(3)
    net = NavSACPolicy(cfg).eval()
    compiled = CompiledPolicy(net)
    for image, vector in observations(cfg.image.shape, 12):
        ref = torch_logits(net, image, vector)
        got = compiled.logits(image, vector)
        assert got.dtype == np.float32 and got.shape == ref.shape
        np.testing.assert_allclose(got, ref, rtol=1e-5, atol=1e-6)
        p = compiled.probabilities(image, vector)
        assert p.dtype == np.float64 and abs(p.sum() - 1.0) < 1e-12
        np.testing.assert_allclose(p, torch.softmax(torch.from_numpy(ref).double(), 0).numpy(), atol=1e-6)


@pytest.mark.parametrize("method", ["hylear", "navsac-p"])
def test_the_shipped_policies_compile_to_the_same_logits(method):
    loaded = load_policy(DEFAULT_CHECKPOINTS[method])
    compiled = CompiledPolicy(loaded.net)
    for image, vector in observations(loaded.config.image.shape, 6, seed=1):
        np.testing.assert_allclose(
            compiled.logits(image, vector), torch_logits(loaded.net, image, vector), rtol=1e-5, atol=1e-5
        )


def test_it_follows_new_weights_when_loaded_again():
    cfg = NavSACConfig(**RGB)
    torch.manual_seed(0)
    net = NavSACPolicy(cfg).eval()
    compiled = CompiledPolicy(net)
    image, vector = next(observations(cfg.image.shape, 1))
    before = compiled.logits(image, vector)
    with torch.no_grad():
        net.policy.net[-1].bias += torch.tensor([5.0, 0.0, -5.0])
    assert np.array_equal(compiled.logits(image, vector), before)  # a copy of the weights, until loaded
    compiled.load(net)
    np.testing.assert_allclose(compiled.logits(image, vector), before + [5.0, 0.0, -5.0], atol=1e-5)


def test_a_convolution_it_does_not_compute_or_an_observation_of_another_size_is_refused():
    net = NavSACPolicy(NavSACConfig(**RGB)).eval()
    compiled = CompiledPolicy(net)
    image, vector = next(observations((48, 48, 3), 1))
    with pytest.raises(ValueError, match="other sizes"):
        compiled.logits(image[:40], vector)
    with pytest.raises(ValueError, match="other sizes"):
        compiled.logits(image, vector[:-1])
    with pytest.raises(ValueError, match="other sizes"):  # more channels than the weights: read out of bounds
        compiled.logits(np.concatenate([image, image[..., :1]], axis=2), vector)
    net.trunk.conv[0].padding = (1, 1)
    with pytest.raises(ValueError, match="does not compute"):
        CompiledPolicy(net)
