# Owned by the fusion work; lists only files that exist.
