"""Rig -> Model: mesh, DOF map, element tables."""
from .mesh import Mesh, build_mesh  # noqa: F401
from .model import Model, build_model  # noqa: F401
