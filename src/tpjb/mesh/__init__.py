"""Structured meshes: the Q8 film mesh of a pad (``film``) and the Hex20 pad solid (``pad``).

The pad solid's film face *is* the film mesh: both are built from the same 1-D node lines, so a film
node and the pad-face node at the same (θ, z) share one index map.
"""

from tpjb.mesh.film import FilmMesh, build_film_mesh, graded_lines

__all__ = ["FilmMesh", "build_film_mesh", "graded_lines"]
