"""Matplotlib figures (``matplotlib.figure.Figure``, no pyplot state): fields, paper, validation, rotor."""
