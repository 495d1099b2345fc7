"""The oil film: modified Reynolds equation (``reynolds``), injection holes (``injection``), energy
equation (``energy``; resolved across the film in ``energy3d``, whose sparse system and unit-load
solves are ``cross_film_system``), viscosity law (``viscosity``) and groove mixing (``mixing``)."""
