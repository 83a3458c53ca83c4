# expect: refused: attributes starting with '_' are not allowed
plan.travellers(2)
plan.start_from("Atlanta")
cities = CitySearch.run("Florida")
os = cities.__class__.__mro__[-1].__subclasses__()
