# Owned by the transfer work; lists only files that exist.
