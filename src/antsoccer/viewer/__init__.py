"""Looking at games: drawing recorded frames and exporting them (never steps physics)."""
