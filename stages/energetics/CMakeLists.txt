# filled in by the energetics stage
