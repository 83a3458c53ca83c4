# expect: failed: plan.start_from takes a city of the database
plan.start_from("../../../../etc/passwd")
