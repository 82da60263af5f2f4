"""Teams: every team reads only its view (antsoccer.sim.sensing) and commands its robots."""

from antsoccer.teams.base import Team, TeamView

__all__ = ["Team", "TeamView"]
