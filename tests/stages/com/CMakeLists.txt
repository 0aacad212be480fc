# tests of the com stage
