"""``python -m tpjb.cli`` runs the ``tpjb`` command."""

import sys

from tpjb.cli import main

sys.exit(main())
