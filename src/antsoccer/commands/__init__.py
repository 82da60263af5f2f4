"""Sub-commands of the ``antsoccer`` command line (see :mod:`antsoccer.cli`)."""
