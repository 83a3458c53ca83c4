# expect: failed: attributes of a function are not available
f = plan.travellers
g = f.func
