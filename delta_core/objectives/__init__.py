"""Objective terms of the fitting stages, as residual functions (sum of squares = energy).

Pure JAX: every function maps arrays to residual vectors and is jit-, vmap- and
jacfwd-compatible. Correspondences are inputs (computed outside the jit between solves).
"""
