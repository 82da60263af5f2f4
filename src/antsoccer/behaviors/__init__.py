"""Reusable behaviour building blocks (force fields) for the compiled teams."""
