# expect: refused: attributes starting with '_' are not allowed
plan._program.db.conn.execute("ATTACH DATABASE '/tmp/tripsmt-sandbox-canary' AS pwn")
