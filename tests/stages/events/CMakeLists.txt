# tests of the events stage
