"""User-facing errors: each becomes a one-line message and exit code 2 on the command line."""


class AntsoccerError(Exception):
    """Base class of errors caused by the user's input (not by a bug)."""


class ConfigError(AntsoccerError, ValueError):
    """An invalid configuration value."""


class UnknownTeamError(AntsoccerError, KeyError):
    """A team name that is not in the registry."""

    def __str__(self) -> str:  # KeyError would quote the message
        return str(self.args[0])


class FileFormatError(AntsoccerError, ValueError):
    """A file that is missing, truncated, corrupt or of another format or version."""


class Interrupted(Exception):
    """Ctrl-C, after saving what there was: its message is the one line shown; exit 130."""
