"""Exchange with other rotordynamics tools: :mod:`tpjb.interop.ross` (ROSS, the ``ross`` extra)."""
