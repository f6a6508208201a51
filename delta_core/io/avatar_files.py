"""The avatar's output files in a folder: GLB, zipped OBJ, PLY and measurements JSON.

Each file is written to a temporary name and renamed, so a reader never sees half a file.
"""

from __future__ import annotations

import json
from pathlib import Path

from delta_core.export.rigged_mesh import Animation, RiggedMesh

#: Output kind -> file name.
AVATAR_FILES = {"glb": "avatar.glb", "obj": "avatar_obj.zip", "ply": "avatar.ply",
                "measurements": "measurements.json"}


def write_avatar_files(folder: Path, mesh: RiggedMesh, *, animation: Animation | None = None,
                       texture_size: int | None = None, measured: dict[str, float] | None = None
                       ) -> dict[str, Path]:
    """Write the avatar's files into ``folder`` (created if needed); returns kind -> path.

    ``measured`` (from :func:`delta_core.export.measurements.measurements`) adds
    ``measurements.json``; it is left out when None.
    """
    from delta_core.export.gltf import write_glb
    from delta_core.export.measurements import measurement_report
    from delta_core.export.obj import write_obj_zip
    from delta_core.export.ply import write_ply

    contents = {
        "glb": write_glb(mesh, animation=animation, texture_size=texture_size),
        "obj": write_obj_zip(mesh),
        "ply": write_ply(mesh),
    }
    if measured is not None:
        contents["measurements"] = json.dumps(measurement_report(measured), indent=1).encode()
    folder.mkdir(parents=True, exist_ok=True)
    written = {}
    for kind, data in contents.items():
        path = folder / AVATAR_FILES[kind]
        partial = path.with_name(path.name + ".partial")
        partial.write_bytes(data)
        partial.replace(path)
        written[kind] = path
    return written
