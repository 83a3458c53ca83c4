"""The plan as a printable Markdown itinerary (filled in in the next step)."""
