# Owned by the render work; lists only files that exist.
