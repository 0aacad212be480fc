# tests of the load stage
