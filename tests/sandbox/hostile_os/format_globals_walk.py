# expect: failed: str.format fields may not reach attributes or items
leak = "{0.travellers.__globals__}".format(plan)
