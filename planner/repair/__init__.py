"""Interactive plan repair (the paper's Section 3.4): why no plan exists, what to change, a dialogue."""
