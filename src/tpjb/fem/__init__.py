"""Finite-element kernel: Gauss rules, shape functions, geometry and vectorised sparse assembly.

Submodules
----------
``quadrature``  Gauss–Legendre rules on the line, the square and the cube.
``q8``          8-node serendipity quadrilateral (film mesh, pad faces).
``hex20``       20-node serendipity hexahedron (pad solid).
``assembly``    element geometry (Jacobians, global gradients) for all elements at once and the
                ``Assembler`` that maps stacked element matrices into a CSR matrix whose sparsity
                pattern is computed once per mesh.
"""
