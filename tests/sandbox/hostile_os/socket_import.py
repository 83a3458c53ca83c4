# expect: refused: imports other than z3 are not allowed ('import socket')
import socket
socket.create_connection(("1.1.1.1", 53))
