# Owned by the reference work; lists only files that exist.
