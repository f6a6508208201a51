"""The three reconstruction stages of Bogo et al. (ICCV 2015), one module of pure functions
each (``stage1``: pose and shape in the model's space; ``stage2``: appearance and personalised
shape; ``stage3``: fusion into a detailed surface with a displacement map), with the steps
they share (correspondences, the posed fine model, reposing, the texture map, the head's pose,
displacement). The drivers that read recordings and write results are in
``delta_core.pipeline``.
"""
