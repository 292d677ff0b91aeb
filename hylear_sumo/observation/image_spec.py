"""The geometry of a bird's-eye image (:class:`ImageSpec`) and the three the package draws, numpy-free.

The learners' hyperparameters (``learning/configs.py``) start with the image's, and the command line
checks ``train --set`` against them without importing numpy (tests/test_cli_imports.py); the drawing
itself is :mod:`hylear_sumo.observation.image`, which imports these from here.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ImageSpec:
    """Geometry and drawing constants of a bird's-eye image."""

    height: int = 84  # px
    width: int = 84  # px
    resolution: float = 0.5  # m per px
    #: Row of the ego's footprint centre: 72 puts it 6 m above the bottom edge, 36 m of road ahead.
    ego_row: int = 72
    #: Pedestrians are drawn as discs of at least this radius so that a 0.25 m disc shows at 0.5 m/px.
    ped_draw_radius: float = 0.6  # m
    #: How far ahead along the planned path is drawn, and for how long pedestrians are predicted.
    planned_length: float = 45.0  # m
    prediction_horizon: float = 3.0  # s
    #: Spacing of the points that draw a path, as a fraction of the resolution (no gaps between pixels).
    path_spacing: float = 0.5
    #: False: an RGB picture (section 7); True: the layered observation, one quantity per channel
    #: (:data:`LAYER_NAMES`, drawn by :mod:`hylear_sumo.observation.layers`).
    layers: bool = False

    @property
    def ego_col(self) -> int:
        return self.width // 2

    @property
    def channels(self) -> int:
        return len(LAYER_NAMES) if self.layers else 3

    @property
    def shape(self) -> tuple[int, int, int]:
        return (self.height, self.width, self.channels)


#: The channels of a layered observation image, in order (observation/layers.py says what each holds).
LAYER_NAMES = ("ground", "route", "vehicles", "pedestrians", "ped_forward", "ped_left", "unseen")


#: The observation image of section 7: 84 x 84 px at 0.5 m/px (42 m square, 36 m ahead, 6 m behind).
OBSERVATION_IMAGE = ImageSpec()
#: The learners' RGB image (the weights trained before issue 21's layered image): 48 x 48 px at 0.8 m/px,
#: the ego's centre at row 42 (33.6 m ahead: more than the 19.3 m braking distance at the limit plus 2 s
#: of a walker), and pedestrians drawn at least 0.8 m in radius so that each covers whole pixels. The
#: small image keeps a CNN update near 50 ms on one core (shared/spec/cpu-learning.md).
LEARNER_IMAGE = ImageSpec(height=48, width=48, resolution=0.8, ego_row=42, ped_draw_radius=0.8)
#: The learners' layered image (issue 21): 60 x 40 px at 1.0 m/px, the ego's centre at row 55, so the view
#: reaches 55 m ahead (beyond the driver's 50 m visibility range and the 47 m at which IS-DESPOT was seen
#: to brake) and 20 m to each side in 2,400 pixels (the 48 x 48 image has 2,304); seven channels make the
#: first convolution dearer (docs/learning.md, "The layered observation", measures an update). Pedestrians
#: are discs of at least 1 m radius, with their velocity in two channels.
LAYERED_IMAGE = ImageSpec(
    height=60, width=40, resolution=1.0, ego_row=55, ped_draw_radius=1.0, planned_length=60.0, layers=True
)
#: The ``render()`` frame for people: 320 x 320 px at 0.15 m/px (48 m square), the same layout.
RENDER_IMAGE = ImageSpec(height=320, width=320, resolution=0.15, ego_row=280, ped_draw_radius=0.3)
