# tests of the energetics stage
