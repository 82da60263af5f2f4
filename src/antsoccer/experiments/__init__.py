"""Experiments built on games: curriculum, sweeps, store, figures, and the MarketTeam tuner
(:mod:`antsoccer.experiments.ga`)."""
