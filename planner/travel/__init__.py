"""Travel planning as a program of nine sections over one section API (the travel domain)."""
