"""What the body measurements are (their definitions after ISO 8559-1 / ISO 7250-1, the
standards' clauses, landmarks and unit) and the measurements document: plain data, no
numerics, so that readers of measurements (the HTTP gateway) need not import the geometry of
:mod:`delta_core.export.measurements`, which takes them."""

from __future__ import annotations

import math

#: How each measurement is taken (name -> definition), for ``avatar.json`` and the API docs.
DEFINITIONS: dict[str, str] = {
    "height": "stature (ISO 7250-1 4.1.2): vertical distance from the lowest to the highest "
              "point of the body",
    "neck_girth": "neck girth (ISO 8559-1 5.3.2): girth of the neck in the plane "
                  "perpendicular to the neck axis, a third of the way from its base to the head "
                  "joint",
    "shoulder_width": "biacromial breadth (ISO 7250-1 4.2.8), approximated as the distance "
                      "between the tops of the shoulders straight above the shoulder joints",
    "chest_girth": "bust/chest girth (ISO 8559-1 5.3.4): horizontal trunk girth at the bust "
                   "point, the most forward point of the trunk below the armpits",
    "underbust_girth": "under-bust girth (ISO 8559-1 5.3.6): horizontal trunk girth at the "
                       "under-bust fold, where the front of the trunk stops receding below "
                       "the bust point",
    "waist_girth": "waist girth (ISO 8559-1 5.3.10): smallest horizontal trunk girth between "
                   "the lower back and the middle of the chest",
    "hip_girth": "hip girth (ISO 8559-1 5.3.13): largest horizontal trunk girth between the "
                 "crotch and the waist",
    "thigh_girth": "thigh girth (ISO 8559-1 5.3.20): horizontal girth of the thigh 1 cm below "
                   "the crotch, mean of left and right",
    "arm_length": "arm length (ISO 8559-1 5.4.16): top of the shoulder (acromion landmark) "
                  "to elbow joint to wrist joint, mean of left and right",
    "inside_leg": "inside leg length / crotch height (ISO 8559-1 5.4.19): vertical distance "
                  "from the crotch to the floor",
}

METHOD = ("convex-hull girths of planar sections around rig landmarks, lengths between surface "
          "and joint landmarks, on the rest (A-pose) mesh; see delta_core.export.measurements")


#: Version of the measurements document (:func:`measurement_report`); version 2 added the
#: ``measurements`` entries (value, unit, standard, definition, landmarks) beside the
#: version-1 fields ``units``, ``values`` and ``definitions``, which keep their meaning.
REPORT_VERSION = 2

#: Name -> (the standard's clause, the landmarks the value is taken from).
STANDARDS: dict[str, tuple[str, tuple[str, ...]]] = {
    "height": ("ISO 7250-1:2017 4.1.2 stature", ("vertex (top of the head)", "floor")),
    "neck_girth": ("ISO 8559-1:2017 5.3.2 neck girth",
                   ("Neck joint (neck base)", "Head joint")),
    "shoulder_width": ("ISO 7250-1:2017 4.2.8 biacromial breadth (approximation)",
                       ("left acromion", "right acromion")),
    "chest_girth": ("ISO 8559-1:2017 5.3.4 bust girth", ("bust point", "armpits")),
    "underbust_girth": ("ISO 8559-1:2017 5.3.6 underbust girth",
                        ("under-bust fold", "bust point")),
    "waist_girth": ("ISO 8559-1:2017 5.3.10 waist girth",
                    ("LowerBack joint", "Spine joint", "Spine1 joint")),
    "hip_girth": ("ISO 8559-1:2017 5.3.13 hip girth", ("crotch", "waist level")),
    "thigh_girth": ("ISO 8559-1:2017 5.3.20 thigh girth",
                    ("crotch", "hip joints", "knee joints")),
    "arm_length": ("ISO 8559-1:2017 5.4.16 arm length",
                   ("acromion", "elbow joint", "wrist joint")),
    "inside_leg": ("ISO 8559-1:2017 5.4.19 inside leg length", ("crotch", "floor")),
}
#: Unit of every value in the measurements document.
UNIT = "m"


def measurement_report(values: dict[str, float]) -> dict:
    """The JSON document of measurements (``format_version`` :data:`REPORT_VERSION`), for
    ``avatar.json`` and ``measurements.json``: per measurement its value in metres (rounded to
    0.1 mm), unit, the standard's clause, definition and landmarks (``measurements``); also the
    version-1 fields ``units``, ``values`` and ``definitions``, and the method."""
    rounded = {k: round(float(v), 4) for k, v in values.items()}
    entries = {}
    for name, value in rounded.items():
        standard, landmarks = STANDARDS.get(name, (None, ()))
        entries[name] = {"value": None if math.isnan(value) else value, "unit": UNIT,
                         "standard": standard, "definition": DEFINITIONS.get(name),
                         "landmarks": list(landmarks)}
    return {"format_version": REPORT_VERSION, "unit": UNIT, "method": METHOD,
            "measurements": entries,
            "units": "metres", "values": rounded,
            "definitions": {k: DEFINITIONS[k] for k in values if k in DEFINITIONS}}
