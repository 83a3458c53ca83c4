"""Bundled model files: ``registry.toml`` (the known models) and ``stub/`` (recorded transcripts)."""
