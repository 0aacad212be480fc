# tests of the filter stage
