"""The oil film: modified Reynolds equation (``reynolds``), injection holes (``injection``), energy
equation (``energy``), viscosity law (``viscosity``) and groove mixing (``mixing``)."""
