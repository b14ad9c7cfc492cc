"""``python -m gearfault`` is the same as the ``gearfault`` command."""

from gearfault.cli import main

raise SystemExit(main())
