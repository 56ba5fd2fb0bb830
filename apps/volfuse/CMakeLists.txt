# The volfuse CLI.
