"""Finite elements: element kernels (numba, with numpy twins) and global assembly."""
from .assembly import GlobalMatrices, assemble_global_matrices, restrict_to_free  # noqa: F401
