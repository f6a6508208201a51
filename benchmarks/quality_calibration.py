"""Calibrate the quality estimate's error model (:mod:`delta_core.quality`) against ground truth.

    .venv/bin/python benchmarks/quality_calibration.py RUN [RUN ...] [--json OUT]

Each ``RUN`` is ``RECORDING:OUT``: a ``delta synth`` recording and the output folder of
``delta reconstruct RECORDING --out OUT`` (its ``work`` folder is read). Per run the script
computes the coverage and the quality estimate of the last stage (``delta_core.io.quality``),
the avatar's measurements and the true ones (the recording's true shape, ``ground_truth/
subject.json`` ``beta``, ``beta_head``, ``scale``, measured the same way), and prints, per
measurement, the true error beside the coverage of its regions. It then fits the error
model's constants (``base_mm`` per measurement from the best-covered runs, the shared
``coverage_slope`` by least squares, ``z90`` as the 90th percentile of true / typical error)
and reports, with the fitted constants, the share of true errors inside the 90 % intervals
and the rank correlation between the expected and the true errors.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
from scipy.stats import spearmanr

from delta_core.export.avatar import measure_avatar
from delta_core.export.from_model import rigged_mesh_from_model
from delta_core.export.measurements import measurements
from delta_core.io.quality import quality_document
from delta_core.io.work_folder import load_stats
from delta_core.pipeline import load_fitted
from delta_core.quality import ErrorModel, expected_errors, measurement_coverage

#: Runs whose measurement coverage is at least this share of the best run's give ``base_mm``
#: (and the best runs' coverage is ``full_coverage``).
FULL = 0.9


def true_measurements(model, recording: Path) -> dict[str, float]:
    subject = json.loads((recording / "ground_truth" / "subject.json").read_text())
    mesh = rigged_mesh_from_model(model, np.asarray(subject["beta"], np.float32),
                                  np.asarray(subject["beta_head"], np.float32))
    s = float(subject.get("scale", 1.0))
    return measurements(np.asarray(mesh.vertices) * s, mesh.faces,
                        np.asarray(mesh.joints) * s, mesh.joint_names)


def one_run(recording: Path, out: Path) -> dict:
    work = out / "work"
    doc, _ = quality_document(recording, work)
    model, avatar, _ = load_fitted(work)
    fitted, truth = measure_avatar(model, avatar), true_measurements(model, recording)
    stats = load_stats(work, "stage1")
    regions = {k: dict(v) for k, v in doc["regions"].items()}
    rows = {}
    for name in ErrorModel().base_mm:
        rows[name] = {"error_mm": 1000.0 * (fitted[name] - truth[name]),
                      "true_mm": 1000.0 * truth[name]}
    return {"run": out.name, "stage": doc["stage"], "frames": stats["frames"],
            "frames_used": stats["frames_used"], "residual_mm": doc["fit"]["median_residual_mm"],
            "regions": regions, "rows": rows, "rescan_advised": doc["rescan_advised"],
            "reasons": doc["reasons"]}


def with_areas(regions: dict, areas: dict) -> dict:
    return {k: {**v, "area_m2": areas[k]} for k, v in regions.items()}


def fit(runs: list[dict], areas: dict) -> ErrorModel:
    """The error model's constants from the runs (see the module docstring)."""
    ref = ErrorModel().residual_ref_mm
    names = list(ErrorModel().base_mm)
    cov = {(r["run"], m): measurement_coverage(with_areas(r["regions"], areas), m)
           for r in runs for m in names}
    fit_f = {r["run"]: max(1.0, r["residual_mm"] / ref) for r in runs}
    base, full_cov = {}, {}
    for m in names:
        best = max(cov[(r["run"], m)] for r in runs)
        full_cov[m] = round(best, 2)
        full = [abs(r["rows"][m]["error_mm"]) / fit_f[r["run"]] for r in runs
                if cov[(r["run"], m)] >= FULL * best]
        base[m] = round(max(1.0, float(np.mean(full))), 1)
    x, y = [], []
    for r in runs:
        for m in names:
            deficit = max(0.0, 1.0 - cov[(r["run"], m)] / full_cov[m])
            if deficit > 1.0 - FULL:
                x.append(deficit)
                y.append(abs(r["rows"][m]["error_mm"]) / (base[m] * fit_f[r["run"]]) - 1.0)
    x, y = np.array(x), np.array(y)
    slope = float(max(0.0, (x @ y) / (x @ x))) if len(x) else ErrorModel().coverage_slope
    model = ErrorModel(base_mm=base, full_coverage=full_cov, coverage_slope=round(slope, 2),
                       z90=1.0)
    ratios = []
    for r in runs:
        typical = expected_errors(with_areas(r["regions"], areas), r["residual_mm"], model)
        ratios += [abs(r["rows"][m]["error_mm"]) / typical[m]["typical_mm"] for m in names]
    return ErrorModel(base_mm=base, full_coverage=full_cov, coverage_slope=round(slope, 2),
                      z90=round(float(np.percentile(ratios, 90)), 2))


def report(runs: list[dict], areas: dict, model: ErrorModel) -> dict:
    names = list(model.base_mm)
    inside, est, true = 0, [], []
    for r in runs:
        e = expected_errors(with_areas(r["regions"], areas), r["residual_mm"], model)
        for m in names:
            err = abs(r["rows"][m]["error_mm"])
            inside += err <= e[m]["interval_90_mm"][1]
            est.append(e[m]["typical_mm"])
            true.append(err)
    rho = spearmanr(est, true).statistic if len(est) > 2 else float("nan")
    return {"inside_90": inside / max(len(est), 1), "n": len(est), "spearman": float(rho)}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+", help="RECORDING:OUT")
    p.add_argument("--json", type=Path, help="write the runs and the fit here")
    args = p.parse_args()
    runs, areas = [], None
    for spec in args.runs:
        rec, out = (Path(s) for s in spec.split(":"))
        r = one_run(rec, out)
        runs.append(r)
        print(f"{r['run']}: stage {r['stage']}, {r['frames_used']}/{r['frames']} frames, "
              f"residual {r['residual_mm']:.1f} mm, rescan {r['rescan_advised']} "
              f"{r['reasons']}", file=sys.stderr)
    from delta_core.geometry.coverage import body_regions, vertex_areas, vertex_normals_np
    from delta_core.io.quality import _model

    model = _model("female")
    t, f = np.asarray(model.fine.template, np.float64), np.asarray(model.fine.faces)
    regs = body_regions(np.asarray(model.fine.skin_weights), model.joint_names,
                        vertex_normals_np(t, f))
    va = vertex_areas(t, f)
    areas = {n: float(va[regs.mask(n)].sum()) for n in regs.names}
    names = list(ErrorModel().base_mm)
    print("| run | frames | " + " | ".join(f"{m} (c / err mm)" for m in names) + " |")
    for r in runs:
        cells = [f"{measurement_coverage(with_areas(r['regions'], areas), m):.2f} / "
                 f"{r['rows'][m]['error_mm']:+.1f}" for m in names]
        print(f"| {r['run']} | {r['frames_used']}/{r['frames']} | " + " | ".join(cells) + " |")
    fitted = fit(runs, areas)
    print(f"fitted: base_mm={dict(fitted.base_mm)} full_coverage="
          f"{dict(fitted.full_coverage)} coverage_slope={fitted.coverage_slope} "
          f"z90={fitted.z90}")
    print(f"in-sample: {report(runs, areas, fitted)}; with the shipped constants: "
          f"{report(runs, areas, ErrorModel())}")
    if len(runs) > 2:  # leave one run out: fitted on the others, checked on it
        held = [report([r], areas, fit([o for o in runs if o is not r], areas)) for r in runs]
        inside = sum(h["inside_90"] * h["n"] for h in held) / sum(h["n"] for h in held)
        print(f"leave-one-run-out: {inside:.0%} of the true errors inside the 90 % intervals")
    if args.json:
        args.json.write_text(json.dumps({"runs": runs, "fit": {
            "base_mm": dict(fitted.base_mm), "full_coverage": dict(fitted.full_coverage),
            "coverage_slope": fitted.coverage_slope,
            "z90": fitted.z90}}, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
