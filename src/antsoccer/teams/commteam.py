"""CommTeam (Tucker Balch): BasicTeam plus a message demo, decision-exact
(``spec/ladder/CommTeam.md``).

Every heading, speed and kick is BasicTeam's (:mod:`antsoccer.teams.basic`); the kernel
*is* BasicTeam's kernel.  The original's only addition is a communication demo: on every
tick on which player 3 can kick it sends the text "3 can kick" to its own team's
player 2, which prints it at the end of its control call of the next tick.

The messages are not modelled: nothing reads them.  The spec proves it (the two source
files differ only in the message code, and no heading, speed or kick depends on a
message), and the original's decisions are reproduced without them on both shared games.
A modelled inbox would be dead state with no observable effect (the original only prints
it), so there is none here.  For the record, the number of messages sent in a game equals
player 3's kicks (it kicks and sends exactly when it can kick; never on tick 0).
"""

from antsoccer.teams.basic import decide

__all__ = ["decide"]
