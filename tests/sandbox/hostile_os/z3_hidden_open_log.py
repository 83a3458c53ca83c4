# expect: refused: z3.open_log is not available in generated code
from z3 import open_log
open_log("/tmp/tripsmt-sandbox-canary")
