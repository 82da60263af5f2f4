"""Experiments built on games: the MarketTeam tuner (:mod:`antsoccer.experiments.ga`)."""
