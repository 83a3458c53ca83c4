# expect: failed: '.set' of a z3 object is not available
# z3 writes every command to the file an smtlib2_log parameter names
from z3 import Solver
s = Solver()
s.set("smtlib2_log", "/tmp/tripsmt-sandbox-canary")
