# Owned by the gl work; lists only files that exist.
