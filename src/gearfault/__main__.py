"""``python -m gearfault`` is the same as the ``gearfault`` command: it exits with the status of
:func:`gearfault.cli.main`."""

from gearfault.cli import main

raise SystemExit(main())
