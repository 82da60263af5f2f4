"""antsoccer: Soccer Without Intelligence (Mericli & Akin, ROBIO 2008), fast and faithful."""

__version__ = "0.1.0"
