"""Synthetic RGB-D recordings (``delta synth``): a textured body from the Delta model moving in
a room, seen by a simulated Kinect v2 (ray-cast depth and colour, time-of-flight noise)."""
