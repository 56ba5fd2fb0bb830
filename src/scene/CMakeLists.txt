# Owned by the scene work; lists only files that exist.
