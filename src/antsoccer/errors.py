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


class DiskFullError(AntsoccerError):
    """A file could not be written for want of room: a full disk, a file-size limit
    (``ulimit -f``), a quota.  One line: the file, why, and what to do (`hint`)."""

    def __init__(self, path, why: str, hint: str = "free some space (or raise the limit) "
                                                   "and run the command again"):
        self.path, self.why, self.hint = str(path), why, hint
        super().__init__(f"cannot write {self.path}: {why}; {hint}")

    def __reduce__(self):  # from a worker process to the driver, whole
        return (DiskFullError, (self.path, self.why, self.hint))

    def with_hint(self, hint: str) -> "DiskFullError":
        """The same error with another `hint` (a command knows what running again does)."""
        return DiskFullError(self.path, self.why, hint)
