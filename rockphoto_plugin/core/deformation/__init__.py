"""Deformation analysis across survey epochs (seed ch. 5).

Engine only: numpy, scipy and the standard library; no Qt, no QGIS.

Coordinate convention (object system of the seed): X to the right along the
face, Y up, Z toward the viewer (out of the face).  A displacement is always
``epoch - reference`` (where the target went), in metres, expressed in the
reference epoch's frame.

Modules: :mod:`epochs` (reading ``adjust`` output folders), :mod:`alignment`
(SVD fit 5.3.1-5.3.11, S-transformation, congruency test), :mod:`displacement`
(3-DOF tests, MDD, trend/plunge), :mod:`strain` (seed 5.2 area strain, 2D
tensor), :mod:`timeseries`, :mod:`rules` (Tables 5.1.1/5.1.2),
:mod:`forecast` (Fukuzono inverse velocity), :mod:`tscheck` (Table 5.2.2),
:mod:`kinematics` (Markland checks), :mod:`simulate` (synthetic epochs),
:mod:`analysis` (the whole ``compare`` pipeline).
"""
