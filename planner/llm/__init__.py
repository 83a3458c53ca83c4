"""Language-model backends behind one small protocol (:mod:`tripsmt.planner.llm.base`).

The names callers need::

    from tripsmt.planner.llm import Prompt, Grammar, get_backend, open_backend
    from tripsmt.planner.llm.grammar import build, seq, lit, choice, digits, from_json_schema, matches

Backend modules (llama_cpp, stub, openai_local) are imported by the registry only when used;
see docs/llm.md.
"""

from tripsmt.planner.llm.base import (
           Backend,
           Completion,
           Grammar,
           ModelInfo,
           Prompt,
           Scores,
)
from tripsmt.planner.llm.registry import backend_names, get_backend, open_backend

__all__ = ["Backend", "Completion", "Grammar", "ModelInfo", "Prompt", "Scores", "backend_names", "get_backend",
           "open_backend"]
