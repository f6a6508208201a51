"""Avatar outputs: GLB, OBJ zip, PLY and body measurements, built in memory from the plain
:class:`~delta_core.export.rigged_mesh.RiggedMesh` type (no file I/O here)."""
