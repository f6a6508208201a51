"""Examples of the request and response bodies (``services.api.schemas``), shown in the
OpenAPI and checked against their models by the tests."""

from __future__ import annotations

SESSION_CREATE = {"subject_sex": "female", "label": "kiosk-3"}
SESSION_PUBLIC = {
    "id": "5f2c9e1a7b3d4c60",
    "state": "uploaded",
    "subject_sex": "female",
    "label": "kiosk-3",
    "error": None,
    "recording_bytes": 48213504,
    "recording_deleted_at": None,
    "created_at": "2026-12-21T10:00:00Z",
    "updated_at": "2026-12-21T10:00:00Z",
}
SESSION_LIST = {"items": [SESSION_PUBLIC], "total": 1, "limit": 50, "offset": 0}
JOB_CREATE = {"until": "stage2"}
STAGE_PUBLIC = {
    "state": "running",
    "progress": 0.5,
    "message": "frame 4 of 8",
    "started_at": "2026-12-21T10:00:00Z",
    "finished_at": None,
    "seconds": None,
    "stats": {},
}
JOB_PUBLIC = {
    "id": "9a41be07c2d35f18",
    "session_id": "5f2c9e1a7b3d4c60",
    "state": "running",
    "plan": ["stage1", "export"],
    "current_stage": "stage1",
    "progress": 0.25,
    "stages": {
        "stage1": {
            "state": "running",
            "progress": 0.5,
            "message": "frame 4 of 8",
            "started_at": "2026-12-21T10:00:00Z",
            "finished_at": None,
            "seconds": None,
            "stats": {},
        }
    },
    "error": None,
    "attempts": 1,
    "avatar_id": None,
    "created_at": "2026-12-21T10:00:00Z",
    "updated_at": "2026-12-21T10:00:00Z",
    "finished_at": None,
}
JOB_LIST = {
    "items": [
        {
            "id": "9a41be07c2d35f18",
            "session_id": "5f2c9e1a7b3d4c60",
            "state": "running",
            "plan": ["stage1", "export"],
            "current_stage": "stage1",
            "progress": 0.25,
            "stages": {
                "stage1": {
                    "state": "running",
                    "progress": 0.5,
                    "message": "frame 4 of 8",
                    "started_at": "2026-12-21T10:00:00Z",
                    "finished_at": None,
                    "seconds": None,
                    "stats": {},
                }
            },
            "error": None,
            "attempts": 1,
            "avatar_id": None,
            "created_at": "2026-12-21T10:00:00Z",
            "updated_at": "2026-12-21T10:00:00Z",
            "finished_at": None,
        }
    ],
    "total": 1,
    "limit": 50,
    "offset": 0,
}
AVATAR_PUBLIC = {
    "id": "c07d2e9f41a85b36",
    "job_id": "9a41be07c2d35f18",
    "session_id": "5f2c9e1a7b3d4c60",
    "created_at": "2026-12-21T10:00:00Z",
    "measurements": {"height_m": 1.68, "chest_m": 0.91, "waist_m": 0.74, "hips_m": 0.98},
    "stage": "stage3",
    "stages": ["stage1", "stage2", "stage3"],
    "downloads": {
        "glb": "/v1/avatars/c07d2e9f41a85b36.glb",
        "obj.zip": "/v1/avatars/c07d2e9f41a85b36.obj.zip",
        "ply": "/v1/avatars/c07d2e9f41a85b36.ply",
        "poses": "/v1/avatars/c07d2e9f41a85b36/poses",
    },
}
TENANT_SETTINGS = {"recording_retention_days": 30, "anonymise_faces": True}
TENANT_OPERATOR_SETTINGS = {"recording_retention_days": 30, "max_stage": "stage2"}
TENANT_CREATE = {
    "id": "gym-3",
    "name": "Gym 3",
    "recording_retention_days": 30,
    "max_stage": "stage2",
}
TENANT_PUBLIC = {
    "id": "gym-3",
    "name": "Gym 3",
    "recording_retention_days": 30,
    "avatar_retention_days": None,
    "anonymise_faces": True,
    "max_stage": "stage2",
    "created_at": "2026-12-21T10:00:00Z",
    "disabled_at": None,
}
PURGE_PUBLIC = {
    "tenant": {
        "id": "gym-3",
        "name": "Gym 3",
        "recording_retention_days": 30,
        "avatar_retention_days": None,
        "anonymise_faces": True,
        "max_stage": "stage2",
        "created_at": "2026-12-21T10:00:00Z",
        "disabled_at": "2026-12-21T10:00:00Z",
    },
    "objects_removed": 17,
}
AUDIT_EVENT_PUBLIC = {
    "id": 42,
    "at": "2026-12-21T10:00:00Z",
    "tenant_id": "gym-3",
    "key_id": "3e8a1f09",
    "action": "avatar.download",
    "object_kind": "avatar",
    "object_id": "c07d2e9f41a85b36",
    "detail": {"format": "glb"},
}
AUDIT_LIST = {
    "items": [
        {
            "id": 42,
            "at": "2026-12-21T10:00:00Z",
            "tenant_id": "gym-3",
            "key_id": "3e8a1f09",
            "action": "avatar.download",
            "object_kind": "avatar",
            "object_id": "c07d2e9f41a85b36",
            "detail": {"format": "glb"},
        }
    ],
    "total": 1,
    "limit": 100,
    "offset": 0,
}
MEASUREMENT_PUBLIC = {
    "value": 0.7412, "unit": "m", "standard": "ISO 8559-1:2017 5.3.10 waist girth",
    "definition": "waist girth (ISO 8559-1 5.3.10): smallest horizontal trunk girth between "
                  "the lower back and the middle of the chest",
    "landmarks": ["LowerBack joint", "Spine joint", "Spine1 joint"],
    "uncertainty": {"typical_mm": 9.5, "interval_90_mm": [-17.0, 17.0], "coverage": 0.93,
                    "regions": ["trunk"]},
}
MEASUREMENTS_PUBLIC = {
    "avatar_id": "e56590690ca48c03", "stage": "stage2", "unit": "m",
    "method": "convex-hull girths of planar sections around rig landmarks, lengths between "
              "surface and joint landmarks, on the rest (A-pose) mesh",
    "measurements": {"waist_girth": MEASUREMENT_PUBLIC},
    "values": {"waist_girth": 0.7412},
}
POSES_PUBLIC = {
    "frame": "depth camera (x right, y down, z forward), metres",
    "joint_names": ["Hips", "LHipJoint", "..."], "named_joints": {"pelvis": "Hips"},
    "fps": 30.0, "still": False,
    "frames": [{"index": 0, "t_ms": 0.0, "joints": {"pelvis": [0.01, 0.12, 2.21]},
                "joints_m": [[0.01, 0.12, 2.21]], "theta": [0.0, 0.0, 0.0],
                "trans_m": [0.01, 0.12, 2.21]}],
}
WEBHOOK_CREATE = {"url": "https://shop.example/delta/events",
                  "events": ["avatar.ready", "job.failed"], "description": "shop back office"}
WEBHOOK_PUBLIC = {
    "id": "c81d4e2f9a6b3057",
    "tenant_id": "shop",
    "url": "https://shop.example/delta/events",
    "events": ["avatar.ready", "job.failed"],
    "description": "shop back office",
    "created_at": "2026-12-21T10:00:00Z",
}
NEW_WEBHOOK = {**WEBHOOK_PUBLIC, "secret": "whsec_3q2+7w9xKf0pLrT8vYb1NcZ4mHs6uJd5"}
WEBHOOK_ATTEMPT = {"attempt": 1, "at": "2026-12-21T10:05:00Z", "status_code": 200,
                   "error": None, "duration_ms": 84, "next_retry_at": None}
WEBHOOK_DELIVERY = {
    "id": "e5a0b7c3d9f21648",
    "event_id": "7b2f0c9e4d1a8365",
    "event_type": "avatar.ready",
    "state": "succeeded",
    "attempts": 1,
    "next_attempt_at": None,
    "last_status": 200,
    "last_error": None,
    "created_at": "2026-12-21T10:05:00Z",
    "finished_at": "2026-12-21T10:05:00Z",
    "log": [WEBHOOK_ATTEMPT],
    "payload": {"id": "7b2f0c9e4d1a8365", "type": "avatar.ready",
                "created_at": "2026-12-21T10:05:00Z",
                "data": {"job_id": "9a41be07c2d35f18", "avatar_id": "3e8d1c5a0f7b2946"}},
}
WEBHOOK_DELIVERY_LIST = {"items": [WEBHOOK_DELIVERY], "total": 1, "limit": 50, "offset": 0}
