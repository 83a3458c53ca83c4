"""Bundled data: the generated demo database and its generator config (see README.md)."""
