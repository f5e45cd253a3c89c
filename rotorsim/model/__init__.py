"""Mesh and DOF layout."""
from .mesh import Mesh, build_mesh  # noqa: F401
from .model import Layout, layout_dofs  # noqa: F401
