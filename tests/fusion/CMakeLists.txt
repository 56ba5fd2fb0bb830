# Tests of fusion/.
