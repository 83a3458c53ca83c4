# expect: refused: '.gi_frame' is not allowed
g = (x for x in [1])
frame = g.gi_frame
