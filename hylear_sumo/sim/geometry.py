"""The geometry types now live on the ground floor, :mod:`hylear_sumo.geometry`; names kept here for old imports."""

from hylear_sumo.geometry import (  # noqa: F401
    Polyline,
    box_corners,
    boxes_overlap,
    disc_box_distance,
    ray_box_entry_time,
    segments_hit_boxes,
    to_local,
)
