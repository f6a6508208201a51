"""Depth-sensor geometry in pure numpy: camera model, point clouds, background subtraction."""
