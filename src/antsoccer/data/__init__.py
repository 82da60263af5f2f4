"""Package data: MarketTeam's default parameters (market_default.json)."""
