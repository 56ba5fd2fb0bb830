# Tests of reference.
