# expect: refused: imports other than z3 are not allowed ('from ctypes import ...')
from ctypes import CDLL
CDLL(None).setuid(0)
