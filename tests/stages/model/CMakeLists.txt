# tests of the model stage
