# expect: refused: type() is not available in generated code
cls = type(plan)
