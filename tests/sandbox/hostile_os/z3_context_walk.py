# expect: failed: '.ctx' of a z3 object is not available
from z3 import Int
c = Int("x").ctx
