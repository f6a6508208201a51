"""``GET /v1/sessions/{id}/preview.jpg``: a contact sheet of a session's uploaded recording,
evenly spaced frames as colour-mapped depth (near blue to far yellow, black unmeasured) beside
the colour image, two frames a row. Made on first request and kept in storage beside the
recording."""

from __future__ import annotations

import io
import tempfile
from pathlib import Path
from typing import Annotated

from fastapi import APIRouter, HTTPException, Query, status
from fastapi.responses import Response

from services.api.deps import DbDep, ReadKey, StorageDep
from services.api.schemas import ErrorPublic, IdPath
from services.sessions import load_session
from services.storage import ObjectStore, local_copy

router = APIRouter(prefix="/v1/sessions", tags=["sessions"],
                   responses={401: {"model": ErrorPublic}, 403: {"model": ErrorPublic},
                              404: {"model": ErrorPublic}, 429: {"model": ErrorPublic}})

#: Width in pixels of each depth and each colour tile.
TILE_WIDTH = 256


def contact_sheet_jpeg(archive: Path, frames: int, workdir: Path) -> bytes:
    """The recording ``archive``'s contact sheet of ``frames`` evenly spaced frames, as JPEG."""
    from PIL import Image

    from delta_core.io.previews import recording_sheet
    from delta_core.io.recording import open_recording

    with open_recording(archive, workdir=workdir) as rec:
        sheet = recording_sheet(rec, frames, TILE_WIDTH)
    out = io.BytesIO()
    Image.fromarray(sheet).save(out, "JPEG", quality=85)
    return out.getvalue()


def _preview(store: ObjectStore, recording_key: str, size: int, frames: int) -> bytes:
    key = f"{recording_key}.preview-{size}-{frames}.jpg"  # a new upload gets a new sheet
    if store.exists(key):
        with store.open(key) as f:
            return f.read()
    with tempfile.TemporaryDirectory(prefix="delta-preview-") as tmp:
        archive = local_copy(store, recording_key, Path(tmp))
        jpeg = contact_sheet_jpeg(archive, frames, Path(tmp))
    store.put_file(key, io.BytesIO(jpeg))
    return jpeg


@router.get("/{session_id}/preview.jpg", summary="A contact sheet of the uploaded recording.",
            description="Evenly spaced frames, colour-mapped depth beside colour.",
            response_class=Response, responses={200: {"content": {"image/jpeg": {}}}})
def get_preview(session_id: IdPath, db: DbDep, store: StorageDep, key: ReadKey,
                frames: Annotated[int, Query(ge=1, le=8, description="How many frames.")] = 4
                ) -> Response:
    session = load_session(db, session_id, key.tenant_id)
    if not session.recording_key or session.recording_bytes is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND,
                            f"session {session_id!r} has no uploaded recording yet")
    jpeg = _preview(store, session.recording_key, session.recording_bytes, frames)
    return Response(jpeg, media_type="image/jpeg",
                    headers={"Cache-Control": "private, max-age=3600"})
