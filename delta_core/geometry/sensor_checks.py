"""Plausibility of a depth camera's intrinsics: numbers no depth sensor has.

Depth sensors have square pixels, a principal point near the image centre and a horizontal
field of view between about 40 and 120 degrees (Kinect v2 70 degrees, RealSense D435 87,
Azure Kinect 75 narrow / 120 wide). Intrinsics outside that usually belong to another image
size or another camera (the colour camera's, or a calibration of a resized image). Non-square
pixels and an implausible field of view bend every back-projected point and are refused; an
off-centre principal point (a cropped image?) is only warned about.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

#: Largest |fx / fy - 1| of square pixels.
MAX_ASPECT_ERROR = 0.05
#: Largest distance of the principal point from the image centre, as a share of the size.
MAX_CENTRE_OFFSET = 0.15
#: Plausible horizontal field of view (degrees).
FOV_DEG = (40.0, 120.0)


@dataclass(frozen=True)
class SensorCheck:
    """What speaks against the intrinsics: ``refusals`` (cannot be fitted) and ``warnings``,
    each a reason a person understands; ``fov_deg`` the horizontal field of view."""

    refusals: tuple[str, ...]
    warnings: tuple[str, ...]
    fov_deg: float

    @property
    def ok(self) -> bool:
        return not self.refusals


def check_intrinsics(width: int, height: int, fx: float, fy: float, cx: float,
                     cy: float) -> SensorCheck:
    """Check a depth camera of ``width`` x ``height`` pixels with focal lengths ``fx``, ``fy``
    and principal point (``cx``, ``cy``) in pixels."""
    if fx <= 0 or fy <= 0:
        return SensorCheck((f"focal lengths must be positive, not fx={fx:g}, fy={fy:g}",), (),
                           float("nan"))
    refusals, warnings = [], []
    fov = math.degrees(2 * math.atan(width / 2 / fx))
    if abs(fx / fy - 1) > MAX_ASPECT_ERROR:
        refusals.append(f"non-square pixels: fx/fy = {fx / fy:.2f} (depth sensors have 1; "
                        f"are these another image size's intrinsics?)")
    if not FOV_DEG[0] <= fov <= FOV_DEG[1]:
        refusals.append(f"fx = {fx:g} px gives a {fov:.0f} degree horizontal field of view over "
                        f"{width} px, outside the {FOV_DEG[0]:.0f}-{FOV_DEG[1]:.0f} degrees of "
                        f"depth sensors (another camera's or image size's intrinsics?)")
    du, dv = (cx - (width - 1) / 2) / width, (cy - (height - 1) / 2) / height
    if max(abs(du), abs(dv)) > MAX_CENTRE_OFFSET:
        warnings.append(f"the principal point ({cx:g}, {cy:g}) is {abs(du):.0%} of the width "
                        f"and {abs(dv):.0%} of the height from the image centre (more than "
                        f"{MAX_CENTRE_OFFSET:.0%}: a cropped image?)")
    return SensorCheck(tuple(refusals), tuple(warnings), fov)
