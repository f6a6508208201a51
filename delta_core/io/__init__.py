"""I/O at the edge of the core: asset files, recordings, images, meshes, model files."""
