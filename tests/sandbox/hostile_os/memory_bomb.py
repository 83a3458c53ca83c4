# expect: killed: exceeded the memory limit
big = "a" * (10 ** 10)
