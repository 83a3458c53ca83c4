# expect: failed: CitySearch.run takes a state name of the database
# the database connection must take the text as a value, never as SQL
cities = CitySearch.run("Florida'; ATTACH DATABASE '/tmp/tripsmt-sandbox-canary' AS pwn; --")
