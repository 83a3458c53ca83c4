"""Language-model backends behind one small protocol (:mod:`tripsmt.planner.llm.base`)."""
