"""The paper's learner, usable without the simulator (numpy and numba only).

:mod:`~antsoccer.learning.state` (the (ballCell, closest, dominance) encoding),
:mod:`~antsoccer.learning.qlambda` (Watkins Q(lambda), the policy),
:mod:`~antsoccer.learning.rewards` (immediate and delayed rewards),
:mod:`~antsoccer.learning.config` (:class:`LearnerConfig`),
:mod:`~antsoccer.learning.table` (experience-table files),
:mod:`~antsoccer.learning.score` (the paper's score-rate).
"""

from antsoccer.learning.config import LearnerConfig
from antsoccer.learning.score import score_rate
from antsoccer.learning.table import ACTIONS, ExperienceTable

__all__ = ["ACTIONS", "ExperienceTable", "LearnerConfig", "score_rate"]
