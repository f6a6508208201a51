"""How far to trust an avatar: an expected error for each measurement, a coverage map and
whether to scan again, from what the recording saw and how well the fit explains it.

Pure functions over the coverage (:mod:`delta_core.geometry.coverage`) and the stages'
statistics (``stage1.json`` ...); :mod:`delta_core.io.quality` reads the work folder and
writes ``quality.json`` and ``coverage.png``.

The error model (:class:`ErrorModel`): the measurement ``m`` depends on the body regions
:data:`MEASUREMENT_REGIONS` ``[m]``; ``c`` is the area-weighted share of those regions seen at
a good incidence in enough frames (the regions' ``covered``). Its expected absolute error is

    typical_mm = base_mm[m] · (1 + coverage_slope · max(0, 1 − c / full[m]))
                 · max(1, residual / residual_ref)

with ``full[m]`` the coverage a complete turn in front of the sensor gives (eight views 45°
apart: the top of the head, the soles and the insides of the limbs stay unseen even then),
``residual`` the median per-frame fit residual of stage 1 (mm), and the true value lies
within ``± z90 · typical_mm`` of the measured one nine times in ten. The constants come from
stage 1 on ``delta synth`` recordings against their ground truth (the table and the command
are in the docs' "How far to trust an avatar"); they were measured on stage 1 and are kept
for the later stages (which fit the same frames more closely: the intervals are then on the
safe side, not measured).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from delta_core.geometry.coverage import DEFAULT_COVERAGE, REGIONS, Coverage, CoverageSettings
from delta_core.geometry.uv_atlas import UvAtlas, pad_seams

#: Version of the ``quality`` document.
QUALITY_VERSION = 1

TORSO = ("torso_front", "torso_back", "torso_left", "torso_right")
LEGS = ("left_leg", "right_leg")
ARMS = ("left_arm", "right_arm")

#: Measurement (``delta_core.export.measurements.DEFINITIONS``) -> the regions it is taken on.
MEASUREMENT_REGIONS: dict[str, tuple[str, ...]] = {
    "height": ("head", *LEGS, "left_foot", "right_foot"),
    "neck_girth": ("head",),
    "shoulder_width": ("torso_front", "torso_back", *ARMS),
    "chest_girth": TORSO,
    "underbust_girth": TORSO,
    "waist_girth": TORSO,
    "hip_girth": TORSO,
    "thigh_girth": LEGS,
    "arm_length": ARMS,
    "inside_leg": (*LEGS, "torso_front", "torso_back"),
}

#: Region -> how a person names it in the advice.
REGION_WORDS = {
    "head": "the head", "torso_front": "the front", "torso_back": "the back",
    "torso_left": "the left side", "torso_right": "the right side",
    "left_arm": "the left arm", "right_arm": "the right arm",
    "left_hand": "the left hand", "right_hand": "the right hand",
    "left_leg": "the left leg", "right_leg": "the right leg",
    "left_foot": "the left foot", "right_foot": "the right foot",
}


#: From benchmarks/quality_calibration.py on seven `delta synth` runs (docs: How far to trust
#: an avatar): the coverage an eight-view turn gives, and the mean absolute error there.
def _default_full() -> dict[str, float]:
    return {"height": 0.8, "neck_girth": 0.68, "shoulder_width": 0.84, "chest_girth": 0.92,
            "underbust_girth": 0.92, "waist_girth": 0.92, "hip_girth": 0.92,
            "thigh_girth": 0.86, "arm_length": 0.69, "inside_leg": 0.89}


def _default_base_mm() -> dict[str, float]:
    return {"height": 5.2, "neck_girth": 4.2, "shoulder_width": 9.5, "chest_girth": 9.3,
            "underbust_girth": 50.6, "waist_girth": 25.1, "hip_girth": 27.4,
            "thigh_girth": 19.8, "arm_length": 11.2, "inside_leg": 11.0}


@dataclass(frozen=True)
class ErrorModel:
    """The constants of the module docstring's error model (mm; see the docs for the data
    they were fitted to)."""

    base_mm: Mapping[str, float] = field(default_factory=_default_base_mm)
    full_coverage: Mapping[str, float] = field(default_factory=_default_full)
    coverage_slope: float = 0.58
    residual_ref_mm: float = 4.0
    z90: float = 2.35


@dataclass(frozen=True)
class RescanRules:
    """When to advise a new recording: a main region (trunk faces, limbs, head) covered below
    ``min_region_covered`` (never seen: ``seen`` below ``never_seen``); the arms' median
    abduction below ``min_arm_abduction_deg``; fewer than ``min_frames_used`` frames or a
    share below ``min_fitted_share`` fitted; a median residual above ``max_residual_mm``."""

    min_region_covered: float = 0.3
    min_limb_covered: float = 0.2
    never_seen: float = 0.05
    min_arm_abduction_deg: float = 15.0
    min_frames_used: int = 4
    min_fitted_share: float = 0.75
    max_residual_mm: float = 12.0


def measurement_coverage(regions: Mapping[str, Mapping[str, float]], measurement: str
                         ) -> float:
    """Area-weighted ``covered`` share of the regions ``measurement`` depends on."""
    names = MEASUREMENT_REGIONS[measurement]
    area = np.array([regions[n]["area_m2"] for n in names])
    share = np.array([regions[n]["covered"] for n in names])
    return float((area * share).sum() / max(area.sum(), 1e-12))


def expected_errors(regions: Mapping[str, Mapping[str, float]], residual_mm: float,
                    model: ErrorModel = ErrorModel()) -> dict[str, dict]:
    """Per measurement: ``typical_mm`` (expected absolute error), ``interval_90_mm`` ``[-e,
    +e]`` with ``e = z90 · typical_mm``, the ``coverage`` of its regions and the
    ``regions``."""
    fit = max(1.0, residual_mm / model.residual_ref_mm) if np.isfinite(residual_mm) else 2.0
    out = {}
    for name, base in model.base_mm.items():
        c = measurement_coverage(regions, name)
        deficit = max(0.0, 1.0 - c / max(model.full_coverage.get(name, 1.0), 1e-6))
        typical = base * (1.0 + model.coverage_slope * deficit) * fit
        half = model.z90 * typical
        out[name] = {"typical_mm": round(typical, 1),
                     "interval_90_mm": [round(-half, 1), round(half, 1)],
                     "coverage": round(c, 3), "regions": list(MEASUREMENT_REGIONS[name])}
    return out


def arm_abduction_deg(joints: np.ndarray, joint_names: tuple[str, ...] | list[str]
                      ) -> float | None:
    """Median over frames and both arms of the angle (degrees) between the upper arm
    (shoulder joint -> elbow) and the trunk's downward axis (neck -> pelvis), from joints
    ``(T,J,3)`` (any frame, metres); None without those joints. About 0° with the arms
    hanging against the body, 40-50° in an A-pose."""
    names = list(joint_names)
    need = ("Hips", "Neck", "LeftArm", "LeftForeArm", "RightArm", "RightForeArm")
    if any(n not in names for n in need) or len(joints) == 0:
        return None
    j = {n: np.asarray(joints)[:, names.index(n)] for n in need}
    down = j["Hips"] - j["Neck"]
    angles = []
    for shoulder, elbow in (("LeftArm", "LeftForeArm"), ("RightArm", "RightForeArm")):
        arm = j[elbow] - j[shoulder]
        cos = np.einsum("tc,tc->t", arm, down) / np.maximum(
            np.linalg.norm(arm, axis=1) * np.linalg.norm(down, axis=1), 1e-12)
        angles.append(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
    return float(np.median(np.concatenate(angles)))


def _fit_summary(stage1: Mapping) -> dict:
    fits = stage1.get("fits") or []
    residuals = [f["residual_mm"] for f in fits if f.get("residual_mm") is not None]
    return {
        "frames": int(stage1.get("frames", len(fits))),
        "frames_used": int(stage1.get("frames_used", len(fits))),
        "median_residual_mm": float(np.nanmedian(residuals)) if residuals else float("nan"),
        "median_inlier_ratio": float(np.median([f["inlier_ratio"] for f in fits]))
        if fits else 0.0,
        "reinitialised_frames": len(stage1.get("reinitialised_frames", [])),
    }


def rescan_reasons(regions: Mapping[str, Mapping[str, float]], fit: Mapping,
                   abduction_deg: float | None, rules: RescanRules = RescanRules()
                   ) -> list[str]:
    """Why to record again, in words a person understands (empty: no need)."""
    reasons = []
    main = [*TORSO, "head"]
    for name in (*main, *ARMS, *LEGS):
        r = regions[name]
        limit = rules.min_region_covered if name in main else rules.min_limb_covered
        if r["seen"] < rules.never_seen:
            reasons.append(f"{REGION_WORDS[name]} was never seen")
        elif r["covered"] < limit:
            reasons.append(f"{REGION_WORDS[name]} was seen too little "
                           f"({r['covered']:.0%} of it well)")
    if abduction_deg is not None and abduction_deg < rules.min_arm_abduction_deg:
        reasons.append(f"the arms were against the body (about {abduction_deg:.0f}° from "
                       "it; hold them a little away, as in an A)")
    used, total = fit["frames_used"], max(fit["frames"], 1)
    if used / total < rules.min_fitted_share:
        reasons.append(f"few frames could be fitted ({used} of {fit['frames']})")
    elif used < rules.min_frames_used:
        reasons.append(f"the recording holds too few frames ({fit['frames']}; turn slowly "
                       "all the way round)")
    residual = fit["median_residual_mm"]
    if not np.isfinite(residual) or residual > rules.max_residual_mm:
        reasons.append(f"the body model does not explain the depth well (the fit is "
                       f"{residual:.0f} mm off the measured surface)")
    return reasons


def region_confidence(regions: Mapping[str, Mapping[str, float]], residual_mm: float,
                      model: ErrorModel = ErrorModel()) -> dict[str, float]:
    """Per region, 0-1: its ``covered`` share, lowered as the fit residual exceeds the
    error model's reference."""
    fit = min(1.0, model.residual_ref_mm / residual_mm) if residual_mm > 0 else 1.0
    return {name: round(float(r["covered"]) * fit, 3) for name, r in regions.items()}


def estimate_quality(stage: str, regions: Mapping[str, Mapping[str, float]],
                     stage_stats: Mapping[str, Mapping], abduction_deg: float | None,
                     model: ErrorModel = ErrorModel(), rules: RescanRules = RescanRules()
                     ) -> dict:
    """The ``quality`` document (JSON-able) after ``stage``: per region coverage and
    confidence, per measurement the expected error, ``rescan_advised`` and its ``reasons``,
    and the fit's summary. ``regions``: :func:`~delta_core.geometry.coverage.region_coverage`;
    ``stage_stats``: stage name -> its statistics (``stage1`` needed)."""
    fit = _fit_summary(stage_stats["stage1"])
    later = {s: {"mean_residual_mm": st.get("mean_residual_mm")}
             for s, st in stage_stats.items() if s != "stage1"}
    residual = fit["median_residual_mm"]
    confidence = region_confidence(regions, residual, model)
    reasons = rescan_reasons(regions, fit, abduction_deg, rules)
    return {
        "format_version": QUALITY_VERSION, "stage": stage,
        "rescan_advised": bool(reasons), "reasons": reasons,
        "measurements": expected_errors(regions, residual, model),
        "regions": {name: {"covered": round(r["covered"], 3), "seen": round(r["seen"], 3),
                           "mean_frames": round(r["mean_frames"], 2),
                           "confidence": confidence[name]}
                    for name, r in regions.items()},
        "fit": {**fit, "later_stages": later},
        "arm_abduction_deg": None if abduction_deg is None else round(abduction_deg, 1),
        "error_model": "typical_mm = base_mm * (1 + coverage_slope * max(0, 1 - coverage / "
                       "full_coverage)) * max(1, residual / residual_ref); interval = +/- z90 "
                       "* typical_mm "
                       "(calibrated on stage 1; see the docs, How far to trust an avatar)",
        "map": {"file": "coverage.png", "layout": "the model's UV layout (v up, row 0 at v = 1)",
                "colours": "green: seen well in enough frames; yellow: seen, not enough; red: "
                           "never seen; transparent: outside the UV charts"},
    }


def vertex_confidence(coverage: Coverage, settings: CoverageSettings = DEFAULT_COVERAGE
                      ) -> np.ndarray:
    """(V,) 0-1 per vertex: 0 never seen; 0.4-1 seen, rising to 1 with ``min_frames`` frames
    at good incidence."""
    good = np.minimum(coverage.good_count / max(settings.min_frames, 1), 1.0)
    return np.where(coverage.seen_count > 0, 0.4 + 0.6 * good, 0.0)


def confidence_colours(value: np.ndarray) -> np.ndarray:
    """Red (0) -> yellow (0.5) -> green (1) as (...,3) uint8."""
    t = np.clip(np.asarray(value, np.float64), 0.0, 1.0)
    red = np.where(t < 0.5, 220.0, 220.0 * (1.0 - t) * 2.0 + 40.0 * (2.0 * t - 1.0))
    green = np.where(t < 0.5, 60.0 + 300.0 * t, 210.0)
    blue = np.full_like(t, 50.0)
    return np.stack([red, green, blue], axis=-1).clip(0, 255).astype(np.uint8)


def coverage_map(atlas: UvAtlas, faces: np.ndarray, vertex_value: np.ndarray) -> np.ndarray:
    """The per-vertex ``vertex_value (V,)`` (0-1, :func:`vertex_confidence`) painted in the
    model's UV layout: (T,T,4) uint8 RGBA, transparent outside the charts (their neighbours'
    colour under it, so filtered lookups show no seams)."""
    ok = atlas.covered
    values = np.zeros(atlas.face.shape)
    corners = np.asarray(vertex_value, np.float64)[np.asarray(faces)[atlas.face[ok]]]
    values[ok] = np.einsum("nk,nk->n", atlas.bary[ok], corners)
    rgb = pad_seams(confidence_colours(values), ok)
    alpha = np.where(ok, 255, 0).astype(np.uint8)
    return np.concatenate([rgb, alpha[..., None]], axis=-1)


__all__ = ["MEASUREMENT_REGIONS", "REGIONS", "ErrorModel", "RescanRules", "arm_abduction_deg",
           "coverage_map", "estimate_quality", "expected_errors", "measurement_coverage",
           "rescan_reasons", "vertex_confidence"]
