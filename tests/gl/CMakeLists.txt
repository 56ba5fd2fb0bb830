# Tests of gl.
