"""A random synthetic subject: a body of the model's shape space plus personal surface detail.

Real people are not in any PCA space. Two kinds of detail beyond it are added along the rest
surface normals of the fine mesh: a smooth random field (a sum of plane waves of 6-20 cm
wavelength, peak ``fine_mm``) and a few local bulges or dents (Gaussian, 4-9 cm radius, up to
``local_mm``) on the torso and limbs, both damped on hands, feet and the head. Optionally
(``regional_mm`` > 0) large smooth regional fields too: the belly, each side of the chest, each
buttock, each thigh, each hip, the upper back and each shoulder's slope bulge out (or in) by
up to ``regional_mm`` independently (so left and right differ), Gaussian fields of 6-12 cm
radius the shape space can follow only in part.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Bones whose vertices get only ``EXTREMITY_DAMPING`` of the detail.
EXTREMITY_KEYS = ("Hand", "Finger", "Thumb", "Foot", "Toe", "Head", "Neck1")
EXTREMITY_DAMPING = 0.3


@dataclass(frozen=True)
class Subject:
    """``beta (K,)`` and ``beta_head (Kh,)`` shape coefficients (unit normal prior),
    ``offsets (V,3)`` metres of personal detail on the fine mesh (zeros for a clean body)."""

    beta: np.ndarray
    beta_head: np.ndarray
    offsets: np.ndarray


@dataclass(frozen=True)
class DetailSpec:
    """Amplitudes in millimetres and counts of the detail beyond the shape space."""

    fine_mm: float = 3.0
    local_mm: float = 5.0
    n_waves: int = 24
    n_bulges: int = 8
    #: peak of each regional field (belly, chest, buttocks, thighs, ...); 0: none
    regional_mm: float = 0.0


#: Regional fields: name, a probe point outside the body near the region (model rest frame,
#: metres, y up, +x the body's left, +z its front; the field is centred at the rest surface's
#: vertex nearest the probe), radius (m) and whether it bulges outward more often than in.
REGIONS = (
    ("belly", (0.0, 0.98, 0.35), 0.10, True),
    ("chest left", (0.08, 1.24, 0.35), 0.07, True),
    ("chest right", (-0.08, 1.24, 0.35), 0.07, True),
    ("upper back", (0.0, 1.27, -0.35), 0.10, False),
    ("buttock left", (0.08, 0.84, -0.35), 0.08, True),
    ("buttock right", (-0.08, 0.84, -0.35), 0.08, True),
    ("hip left", (0.24, 0.86, 0.03), 0.07, True),
    ("hip right", (-0.24, 0.86, 0.03), 0.07, True),
    ("thigh left", (0.13, 0.58, 0.35), 0.09, True),
    ("thigh right", (-0.13, 0.58, 0.35), 0.09, True),
    ("shoulder left", (0.17, 1.45, 0.0), 0.06, False),
    ("shoulder right", (-0.17, 1.45, 0.0), 0.06, False),
)


def regional_fields(rest: np.ndarray, normals: np.ndarray, damping: np.ndarray,
                    rng: np.random.Generator, peak_mm: float) -> np.ndarray:
    """Offsets (V,3) metres along ``normals (V,3)`` of ``rest (V,3)``: one Gaussian field per
    :data:`REGIONS` entry, its height drawn uniformly in 20-100 % of ``peak_mm`` (outward with
    probability 0.8 for a region that usually bulges, else 0.5), scaled by ``damping (V,)``."""
    field = np.zeros(len(rest))
    for _name, probe, radius, outward in REGIONS:
        centre = rest[np.argmin(((rest - np.asarray(probe)) ** 2).sum(axis=1))]
        sign = 1.0 if rng.uniform() < (0.8 if outward else 0.5) else -1.0
        height = sign * rng.uniform(0.2, 1.0) * peak_mm * 1e-3
        d2 = ((rest - centre) ** 2).sum(axis=1)
        field += height * np.exp(-0.5 * d2 / radius**2)
    return (field * damping)[:, None] * normals


def surface_detail(rest: np.ndarray, normals: np.ndarray, damping: np.ndarray,
                   bulge_sites: np.ndarray, rng: np.random.Generator,
                   spec: DetailSpec = DetailSpec()) -> np.ndarray:
    """Offsets (V,3) metres along ``normals (V,3)`` of ``rest (V,3)``; ``damping (V,)`` scales
    them per vertex, bulges are centred at vertices drawn from ``bulge_sites`` (indices)."""
    direction = rng.normal(size=(spec.n_waves, 3))
    direction /= np.linalg.norm(direction, axis=1, keepdims=True)
    wavenumber = 2 * np.pi / rng.uniform(0.06, 0.2, spec.n_waves)
    phase = rng.uniform(0, 2 * np.pi, spec.n_waves)
    field = np.sin(rest @ (direction * wavenumber[:, None]).T + phase).sum(axis=1)
    field *= spec.fine_mm * 1e-3 / np.abs(field).max()
    centres = rest[rng.choice(bulge_sites, size=spec.n_bulges, replace=False)]
    radius = rng.uniform(0.04, 0.09, spec.n_bulges)
    height = rng.uniform(-1.0, 1.0, spec.n_bulges) * spec.local_mm * 1e-3
    d2 = ((rest[:, None, :] - centres[None]) ** 2).sum(axis=2)
    field = field + (height * np.exp(-0.5 * d2 / radius**2)).sum(axis=1)
    return (field * damping)[:, None] * normals


def random_subject(beta_dims: int, head_dims: int, rest_mean: np.ndarray, normals: np.ndarray,
                   skin_weights: np.ndarray, joint_names: tuple[str, ...],
                   rng: np.random.Generator, clean: bool,
                   spec: DetailSpec = DetailSpec()) -> Subject:
    """Draw shape coefficients (N(0, I) clipped at 2.5 sigma, the head's at half that spread)
    and, unless ``clean``, personal detail placed on ``rest_mean (V,3)`` with ``normals (V,3)``;
    ``skin_weights (V,J)`` tell the hands, feet and head apart (cmu_mb ``joint_names``). The
    regional fields of ``spec.regional_mm`` are added clean or not."""
    beta = np.clip(rng.standard_normal(beta_dims), -2.5, 2.5)
    beta_head = np.clip(0.5 * rng.standard_normal(head_dims), -1.25, 1.25)
    bone = np.argmax(skin_weights, axis=1)
    extremity = np.isin(bone, [i for i, n in enumerate(joint_names)
                               if any(k in n for k in EXTREMITY_KEYS)])
    damping = np.where(extremity, EXTREMITY_DAMPING, 1.0)
    offsets = np.zeros_like(rest_mean)
    if not clean:
        offsets = surface_detail(rest_mean, normals, damping, np.flatnonzero(~extremity), rng,
                                 spec)
    if spec.regional_mm > 0:  # faded out smoothly (by skin weight) on the extremities
        joints = [i for i, n in enumerate(joint_names) if any(k in n for k in EXTREMITY_KEYS)]
        fade = 1.0 - skin_weights[:, joints].sum(axis=1)
        offsets = offsets + regional_fields(rest_mean, normals, fade, rng, spec.regional_mm)
    return Subject(beta, beta_head, offsets)
