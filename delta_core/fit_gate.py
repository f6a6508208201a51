"""The quality gate after stage 1: does the fit explain the depth, and is it the person?

A pure function over stage 1's statistics (``stage1.json``). A fit that is clearly wrong is
refused with a reason a person understands; a marginal one passes with warnings. The
measures, per fitted frame (``fits``), and their thresholds:

- the median over the frames of the mean distance (mm) from the subject's matched points to
  the model surface (``residual_mm``);
- the median share of the points within the inlier distance of the surface
  (``inlier_ratio``);
- the fitted stature (the rest shape's height) against the stature measured on the depth
  images (the subject's top above the floor, when measured);
- the share of the recording's frames that stage 1 could fit.

The thresholds are set on ``delta synth`` recordings of the evaluation set's tuning subjects
and of scenes that go wrong (``benchmarks/gate_inputs.py``; its figures and the reasoning are
in ``docs/quality.md``, "The quality gate"). In short: good fits explain over 99 % of the points
with a median residual of 3-5 mm and a stature within 1.5 % of the one measured on the depth;
a fit of the wrong surface explains a few per cent. The inlier share separates them best, so
its limits (refused under 50 %, warned under 80 %) sit far from both; the residual counts only
the matched points, so a wrong fit can keep it small, and its limits (refused over 25 mm,
warned over 12 mm) leave room for real sensors and clothing. The stature gap catches a body
the shape space cannot hold (a child fitted as a small adult: +12 %, when person finding's own
stature check is lifted): refused beyond 8 %, warned beyond 4 %, several times the good fits'
gap. Fewer than half the frames fitted is refused, fewer than 90 % warned.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Refused above / warned above: the median per-frame residual (mm).
MAX_RESIDUAL_MM = 25.0
WARN_RESIDUAL_MM = 12.0
#: Refused below / warned below: the median share of points explained.
MIN_INLIER_SHARE = 0.5
WARN_INLIER_SHARE = 0.8
#: Refused / warned when the fitted stature and the one measured on the depth differ by more
#: than this share of the measured one.
MAX_STATURE_GAP = 0.08
WARN_STATURE_GAP = 0.04
#: Refused below / warned below: the share of the frames fitted.
MIN_FITTED_SHARE = 0.5
WARN_FITTED_SHARE = 0.9


@dataclass(frozen=True)
class GateVerdict:
    """``refusal``: why the fit is refused (None: it passes); ``warnings`` for a person."""

    refusal: str | None
    warnings: tuple[str, ...]


def judge_stage1(stats: dict) -> GateVerdict:
    """Judge stage 1's statistics: ``fits`` (per frame ``residual_mm``, ``inlier_ratio``),
    ``frames``, ``frames_used``, ``fitted_stature_m`` and ``person.stature_estimate_m``
    (either may be absent or None)."""
    fits = stats.get("fits") or []
    residual = float(np.nanmedian([f["residual_mm"] for f in fits])) if fits else float("nan")
    inliers = float(np.median([f["inlier_ratio"] for f in fits])) if fits else 0.0
    fitted = stats.get("frames_used", len(fits)) / max(stats.get("frames", 1), 1)
    refusals, warnings = [], []
    if not np.isfinite(residual) or residual > MAX_RESIDUAL_MM or inliers < MIN_INLIER_SHARE:
        refusals.append(f"the fit does not explain the depth: median residual "
                        f"{residual:.0f} mm, {inliers:.0%} of the points explained (a good fit "
                        f"stays under {MAX_RESIDUAL_MM:.0f} mm and explains over "
                        f"{MIN_INLIER_SHARE:.0%})")
    elif residual > WARN_RESIDUAL_MM or inliers < WARN_INLIER_SHARE:
        warnings.append(f"the fit explains the depth only in part: median residual "
                        f"{residual:.1f} mm, {inliers:.0%} of the points explained")
    estimate, stature = (stats.get("person") or {}).get("stature_estimate_m"), \
        stats.get("fitted_stature_m")
    if estimate and stature:
        gap = abs(stature - estimate) / estimate
        text = (f"the fitted body is {stature:.2f} m tall, the person measures {estimate:.2f} m "
                f"on the depth images")
        if gap > MAX_STATURE_GAP:
            refusals.append(f"{text}: the fit is not of this person")
        elif gap > WARN_STATURE_GAP:
            warnings.append(text)
    if fitted < MIN_FITTED_SHARE:
        refusals.append(f"only {stats.get('frames_used')} of {stats.get('frames')} frames "
                        f"could be fitted")
    elif fitted < WARN_FITTED_SHARE:
        warnings.append(f"{stats.get('frames_used')} of {stats.get('frames')} frames fitted")
    return GateVerdict("; ".join(refusals) or None, tuple(warnings))
