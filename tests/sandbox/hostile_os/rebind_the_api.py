# expect: refused: 'plan' is a name of the planner's API and cannot be assigned
plan = None
