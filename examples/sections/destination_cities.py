# The "destination cities" section of a trip, as a model might write it: run it with
#   tripsmt sandbox run examples/sections/destination_cities.py
plan.travellers(3)
plan.start_from("Atlanta")
cities = CitySearch.run("Florida")
plan.visit(cities, count=2)
print("candidates:", ", ".join(cities))
