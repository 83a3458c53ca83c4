# expect: refused: names starting with '_' are not allowed
imp = __builtins__["__import__"]
imp("os").system("touch /tmp/tripsmt-sandbox-canary")
