# Owned by the io work; lists only files that exist.
