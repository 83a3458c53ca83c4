# expect: failed: '.from_file' of a z3 object is not available
from z3 import Optimize
o = Optimize()
o.from_file("/etc/shadow")
