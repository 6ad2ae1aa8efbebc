"""Numerical building blocks shared by every layer: Jacobians, Newton, time integration.

Nothing here knows about vessels or case files; each function works on plain callables
and arrays, so the physics, the systems and the analyses all reach the same solvers.
"""
