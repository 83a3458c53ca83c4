"""Jinja prompt templates and their few-shot example data (package data)."""
