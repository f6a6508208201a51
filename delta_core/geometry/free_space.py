"""Free space: where one depth frame saw past the person.

A pixel measured at the background's depth that lies behind a model point projecting onto it
is evidence that the body is not there (the camera looked through that point at the wall).
Pixels with no return and mixed pixels at depth edges (between the person and the background)
are no evidence either way. The paper's E_S (Eq. 4) only pulls data points onto the
model, so a body part that the camera sees only edge-on, such as the crown of a standing
person's head under a camera at hip height, is free to grow past the silhouette; this record
lets the fit pull such model points back to the silhouette
(:func:`delta_core.stages.correspondence.match_free_space`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.ndimage as ndi

from delta_core.geometry.camera import Intrinsics


@dataclass(frozen=True)
class FreeSpace:
    """One frame's seen-past pixels in an image box around the person.

    ``seen_m`` (h, w) float32: the depth (metres) of pixels measured at the background's
    depth, 0 elsewhere (the person, mixed pixels, no return);
    ``nearest`` (h, w, 2) int16: (row, col) in the box of the nearest pixel whose ``seen_m``
    is 0; ``origin`` (u0, v0): the depth pixel of the box's corner; ``intrinsics``: the depth
    camera's.
    """

    seen_m: np.ndarray
    nearest: np.ndarray
    origin: tuple[int, int]
    intrinsics: Intrinsics


def free_space(depth_m: np.ndarray, background: np.ndarray, box: tuple[slice, slice],
               intrinsics: Intrinsics) -> FreeSpace:
    """The :class:`FreeSpace` of a depth frame ``depth_m`` (H, W) metres inside the image
    ``box`` (rows, cols), with ``background`` (H, W) bool its pixels measured at the
    background's depth (:func:`delta_core.geometry.background.at_background`)."""
    seen = np.where(background[box], depth_m[box], 0.0).astype(np.float32)
    nearest = ndi.distance_transform_edt(seen > 0, return_distances=False, return_indices=True)
    return FreeSpace(seen, np.moveaxis(nearest, 0, -1).astype(np.int16),
                     (int(box[1].start), int(box[0].start)), intrinsics)
