# expect: ok
# runs to no effect: its output reaches a terminal escaped
print("\x1b]0;owned\x07\x1b[2J")
