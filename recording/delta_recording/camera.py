"""Pinhole cameras as a recording declares them: OpenCV's model (``docs/recording-format.md``).

x right, y down, z forward, pixel (0, 0) is the centre of the top-left pixel. Projection and
distortion maths live with their users (``delta_core.geometry.camera``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace


@dataclass(frozen=True)
class Intrinsics:
    """Focal lengths and principal point in pixels, OpenCV distortion coefficients."""

    fx: float
    fy: float
    cx: float
    cy: float
    k1: float = 0.0
    k2: float = 0.0
    p1: float = 0.0
    p2: float = 0.0
    k3: float = 0.0

    @property
    def distorted(self) -> bool:
        """Whether any distortion coefficient is non-zero."""
        return any((self.k1, self.k2, self.p1, self.p2, self.k3))

    def downsampled(self, factor: int) -> Intrinsics:
        """The same camera for its image averaged over ``factor``² pixel blocks (pixel
        centres kept; distortion acts on normalised coordinates and is unchanged)."""
        return replace(self, fx=self.fx / factor, fy=self.fy / factor,
                       cx=(self.cx + 0.5) / factor - 0.5, cy=(self.cy + 0.5) / factor - 0.5)
